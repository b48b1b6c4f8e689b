//! What an FMU in a child process costs per FMI call (not run in CI):
//! `cargo bench -p auv-cosim-core --bench isolate` (after `auv-cosim package`, which puts the
//! host program in target/fmu; `AUV_FMU_HOST` names another).
//!
//! One AuvPlant instance in this process and one in a child (`importer::isolated`), both
//! initialized alike, take turns: [`ROUNDS`] rounds of [`CALLS`] calls each of
//! `fmi2GetReal` of one variable (the cheapest call: what it costs is the round trip) and of
//! `fmi2DoStep` by 0.01 s. The figures are the medians over the rounds of the time per call,
//! and their difference, the cost of a round trip. Both instances must end in the same state,
//! which is checked, bit for bit.
//!
//! Then the transports alone, without an FMU, between this process and a copy of it started as
//! an echo (`--echo …`): a 16-byte ping-pong over a pair of pipes (what `Isolated` does), and a
//! counter handshake in shared memory (a file in /dev/shm mapped by both), waiting on a futex
//! at once or after spinning: what a shared-memory transport would cost on this machine.

use auv_cosim_core::importer::isolated::{find_host, Isolated};
use auv_cosim_core::importer::{Fmu, Simulator};
use auv_cosim_core::model_description::Wire;
use auv_cosim_core::package::ensure_project_fmu;
use std::io::{Read, Write};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

#[path = "../../benches/common/mod.rs"]
mod common;
use common::{cpu_model, cpu_time, load_average, median};

const ROUNDS: usize = 21;
const CALLS: usize = 5000;
const H: f64 = 0.01;

/// A ready instance: experiment set up, initialized.
fn ready(mut s: Box<dyn Simulator>) -> Box<dyn Simulator> {
    s.setup_experiment(None, 0.0, None).unwrap();
    s.enter_initialization_mode().unwrap();
    s.exit_initialization_mode().unwrap();
    s
}

/// Seconds per call of `call` over [`CALLS`] calls.
fn per_call(mut call: impl FnMut(usize)) -> f64 {
    let t = Instant::now();
    for i in 0..CALLS {
        call(i);
    }
    t.elapsed().as_secs_f64() / CALLS as f64
}

/// Spins before a futex wait in the spinning handshake (about 20-50 us here).
const SPINS: u32 = 20_000;

/// Wait until `word` is no longer `old`: spin `spins` times, then sleep on the futex.
fn wait_change(word: &AtomicU32, old: u32, spins: u32) -> u32 {
    for _ in 0..spins {
        let v = word.load(Ordering::Acquire);
        if v != old {
            return v;
        }
        std::hint::spin_loop();
    }
    loop {
        let v = word.load(Ordering::Acquire);
        if v != old {
            return v;
        }
        // SAFETY: FUTEX_WAIT on a live, aligned u32 of a shared mapping.
        unsafe {
            libc::syscall(
                libc::SYS_futex,
                word.as_ptr(),
                libc::FUTEX_WAIT,
                old,
                0usize,
            );
        }
    }
}

fn set_and_wake(word: &AtomicU32, v: u32) {
    word.store(v, Ordering::Release);
    // SAFETY: FUTEX_WAKE on a live, aligned u32 of a shared mapping.
    unsafe { libc::syscall(libc::SYS_futex, word.as_ptr(), libc::FUTEX_WAKE, 1) };
}

/// The two counters (request, answer) of the file at `path`, mapped shared, a cache line apart.
fn counters(path: &str) -> &'static [AtomicU32; 32] {
    let f = std::fs::OpenOptions::new()
        .read(true)
        .write(true)
        .open(path)
        .unwrap();
    f.set_len(4096).unwrap();
    // SAFETY: a fresh shared mapping of a 4096-byte file, never unmapped (the process ends).
    let p = unsafe {
        use std::os::fd::AsRawFd;
        let flags = libc::PROT_READ | libc::PROT_WRITE;
        libc::mmap(
            std::ptr::null_mut(),
            4096,
            flags,
            libc::MAP_SHARED,
            f.as_raw_fd(),
            0,
        )
    };
    assert_ne!(p, libc::MAP_FAILED);
    // SAFETY: 128 zeroed, aligned bytes of the mapping, shared only through atomics.
    unsafe { &*(p as *const [AtomicU32; 32]) }
}

/// The echo child: answer every ping until the pipe ends or the counter says stop (0).
fn echo(args: &[String]) {
    match args {
        [kind] if kind == "pipe" => {
            let (mut i, mut o) = (std::io::stdin().lock(), std::io::stdout().lock());
            let mut b = [0u8; 16];
            while i.read_exact(&mut b).is_ok() {
                o.write_all(&b).unwrap();
                o.flush().unwrap();
            }
        }
        [kind, path, spins] if kind == "shm" => {
            let c = counters(path);
            let spins = spins.parse().unwrap();
            let mut last = 0;
            loop {
                last = wait_change(&c[0], last, spins);
                if last == u32::MAX {
                    return;
                }
                set_and_wake(&c[16], last);
            }
        }
        _ => panic!("--echo pipe | --echo shm FILE SPINS"),
    }
}

/// Seconds per round trip of `CALLS` pings through a child started with `--echo pipe`.
fn pipe_round_trips(rounds: usize) -> Vec<f64> {
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args(["--echo", "pipe"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let (mut to, mut from) = (child.stdin.take().unwrap(), child.stdout.take().unwrap());
    let mut b = [7u8; 16];
    let times = (0..rounds)
        .map(|_| {
            per_call(|_| {
                to.write_all(&b).unwrap();
                from.read_exact(&mut b).unwrap();
            })
        })
        .collect();
    drop(to);
    child.wait().unwrap();
    times
}

/// Seconds per round trip of the shared-memory handshake, spinning `spins` times first.
fn shm_round_trips(rounds: usize, spins: u32) -> Vec<f64> {
    let file = tempfile::Builder::new()
        .prefix("auv-isolate-bench-")
        .tempfile_in("/dev/shm");
    let file = file.unwrap_or_else(|_| tempfile::NamedTempFile::new().unwrap());
    let path = file.path().to_str().unwrap().to_string();
    let c = counters(&path);
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args(["--echo", "shm", &path, &spins.to_string()])
        .spawn()
        .unwrap();
    let mut seq = 0u32;
    let times = (0..rounds)
        .map(|_| {
            per_call(|_| {
                seq += 1;
                set_and_wake(&c[0], seq);
                while wait_change(&c[16], seq - 1, spins) != seq {}
            })
        })
        .collect();
    set_and_wake(&c[0], u32::MAX);
    child.wait().unwrap();
    times
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Some(at) = args.iter().position(|a| a == "--echo") {
        return echo(&args[at + 1..]);
    }
    let path = ensure_project_fmu("AuvPlant").unwrap();
    let fmu = Fmu::load(&path).unwrap();
    let vr = fmu
        .md
        .variables
        .iter()
        .find(|v| v.name == "z")
        .unwrap()
        .value_reference;
    let host = find_host(None).unwrap();
    let limit = Duration::from_secs(60);
    let child = Isolated::spawn(&host, &path, "child", false, false, limit).unwrap();
    let mut sims = [
        ready(fmu.simulator("inside", false).unwrap()),
        ready(Box::new(child)),
    ];
    let mut get = [Vec::new(), Vec::new()];
    let mut step = [Vec::new(), Vec::new()];
    let mut t = [0.0f64; 2];
    let mut z = [0.0];
    for _ in 0..ROUNDS {
        for (k, s) in sims.iter_mut().enumerate() {
            get[k].push(per_call(|_| {
                s.get_numbers(Wire::Float64, &[vr], &mut z).unwrap()
            }));
            step[k].push(per_call(|_| {
                s.step(t[k], H).unwrap();
                t[k] += H;
            }));
        }
    }
    let mut last = [[0.0]; 2];
    for (k, s) in sims.iter_mut().enumerate() {
        s.get_numbers(Wire::Float64, &[vr], &mut last[k]).unwrap();
    }
    assert_eq!(
        last[0][0].to_bits(),
        last[1][0].to_bits(),
        "the two instances differ"
    );
    let transports = [
        ("pipes", pipe_round_trips(ROUNDS)),
        ("shm, futex at once", shm_round_trips(ROUNDS, 0)),
        ("shm, spin then futex", shm_round_trips(ROUNDS, SPINS)),
    ];
    println!("CPU: {}; load average {}", cpu_model(), load_average());
    println!("this process's CPU time: {:.2} s", cpu_time());
    println!("host: {}", host.display());
    println!("{ROUNDS} rounds of {CALLS} calls, medians of the time per call:");
    for (what, series) in [
        ("fmi2GetReal (1 value)", get),
        ("fmi2DoStep (0.01 s)", step),
    ] {
        let [inside, child] = series.map(median);
        println!(
            "  {what:<22} in process {:>8.3} us, in a child {:>8.3} us: round trip {:>7.3} us",
            inside * 1e6,
            child * 1e6,
            (child - inside) * 1e6
        );
    }
    println!(
        "the transports alone, 16-byte ping-pong with an echo process, median per round trip:"
    );
    for (what, series) in transports {
        println!("  {what:<22} {:>8.3} us", median(series) * 1e6);
    }
}
