//! `auv-hostile`: the hostile-caller suite's runner (single-threaded, so it
//! may fork a child per case).
//!
//! ```text
//! auv-hostile matrix                      every function in every state
//! auv-hostile fuzz [--fmu ID] [--cases N] [--seed S] [--calls K] [--interface cs|me]
//! auv-hostile regress NAME                one named regression case
//! auv-hostile list                        the named cases
//! ```
//!
//! `--cases` defaults to `AUV_HOSTILE_CASES` (else 40 per FMU), `--seed` to
//! `AUV_HOSTILE_SEED` (else 1); `--interface me` fuzzes Model Exchange instances of the FMUs
//! that declare `<ModelExchange>` instead of co-simulation ones (`cs`, the default);
//! `AUV_HOSTILE_TIMEOUT` is the per-case limit
//! in seconds (else 10). FMUs come from `AUV_FMU_DIR` (else
//! `target/fmu`). Prints every finding and a summary line of counts; the
//! exit status is 1 when anything was found, 2 on a usage error.

use auv_hostile::fuzz::{self, Interface};
use auv_hostile::{fmi, fmi3, matrix, matrix3, regress, tally::Tally};
use std::time::Duration;

fn env_or<T: std::str::FromStr>(key: &str, default: T) -> T {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn flag<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> Result<T, String> {
    match args.iter().position(|a| a == name) {
        None => Ok(default),
        Some(i) => args
            .get(i + 1)
            .and_then(|v| v.parse().ok())
            .ok_or_else(|| format!("{name} needs a value")),
    }
}

fn run(args: &[String]) -> Result<(String, Tally), String> {
    let timeout = Duration::from_secs_f64(env_or("AUV_HOSTILE_TIMEOUT", 10.0));
    let what = args.first().map(String::as_str).unwrap_or("");
    if what == "list" {
        for c in regress::CASES {
            println!("{} ({})", c.name, c.fmu);
        }
        return Ok(("list".into(), Tally::default()));
    }
    let mut fmus = fmi::load_all()?;
    let mut fmus3 = fmi3::load_all()?;
    let only: String = flag(&args[1.min(args.len())..], "--fmu", String::new())?;
    if !only.is_empty() {
        fmus.retain(|f| f.description.model_identifier == only);
        fmus3.retain(|f| f.description.model_identifier == only);
        if fmus.is_empty() {
            return Err(format!("no packaged FMU {only}"));
        }
    }
    match what {
        "matrix" => {
            let mut tally = matrix::run(&fmus, timeout);
            tally.merge(matrix3::run(&fmus3, timeout));
            Ok(("matrix (FMI 2.0 and 3.0)".into(), tally))
        }
        "fuzz" => {
            let rest = &args[1..];
            let cases = flag(rest, "--cases", env_or("AUV_HOSTILE_CASES", 40usize))?;
            let seed = flag(rest, "--seed", env_or("AUV_HOSTILE_SEED", 1u64))?;
            let calls = flag(rest, "--calls", fuzz::DEFAULT_CALLS)?;
            let (interface, what) = match flag(rest, "--interface", String::from("cs"))?.as_str() {
                "cs" => (Interface::CoSimulation, "fuzz"),
                "me" => (Interface::ModelExchange, "Model Exchange fuzz"),
                other => return Err(format!("--interface is cs or me, not {other}")),
            };
            if interface == Interface::ModelExchange
                && !fmus.iter().any(|f| f.description.model_exchange)
            {
                return Err("no packaged FMU here declares <ModelExchange>".into());
            }
            let label = format!(
                "{what} ({cases} sequences of {calls} calls per FMU and FMI version from seed {seed})"
            );
            let mut tally = fuzz::run(&fmus, interface, seed, cases, calls, timeout);
            tally.merge(fuzz::run(&fmus3, interface, seed, cases, calls, timeout));
            Ok((label, tally))
        }
        "regress" => {
            let name = args.get(1).ok_or("regress needs a case name (see `list`)")?;
            Ok((format!("regress {name}"), regress::run(&fmus, name, timeout)?))
        }
        _ => Err("usage: auv-hostile matrix | fuzz [--fmu ID] [--cases N] [--seed S] [--calls K] [--interface cs|me] | regress NAME | list".into()),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok((what, tally)) => {
            for line in &tally.details {
                println!("{line}");
            }
            println!("hostile {what}: {tally}");
            std::process::exit(if tally.clean() { 0 } else { 1 });
        }
        Err(e) => {
            eprintln!("auv-hostile: {e}");
            std::process::exit(2);
        }
    }
}
