//! The child's side: `auv-fmu-host <fmu> <instance> <debug 0|1>` loads the FMU with the
//! in-process importer, says hello, then answers one request per frame until its input ends.

use super::codec::{self, Body, Frame, ERR, OK};
use super::op;
use crate::importer::{FmiError, Fmu, Simulator};
use crate::stderr::say;
use std::fs::File;
use std::io::{self, Read, Write};
use std::os::fd::FromRawFd;
use std::process::ExitCode;

/// The host program: arguments as [`super::Isolated::spawn`] passes them. Requests come on
/// standard input, answers go out on what was standard output; the FMU's own prints to
/// standard output go to standard error instead, so they cannot corrupt an answer.
pub fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [fmu, name, debug] = args.as_slice() else {
        say(format_args!(
            "usage: auv-fmu-host <fmu> <instance> <debug 0|1> (started by the master)"
        ));
        return ExitCode::from(2);
    };
    // SAFETY: dup/dup2 on the standard descriptors, before any other thread exists.
    let answers = unsafe {
        let fd = libc::dup(1);
        if fd < 0 || libc::dup2(2, 1) < 0 {
            say(format_args!("auv-fmu-host: {}", io::Error::last_os_error()));
            return ExitCode::from(2);
        }
        File::from_raw_fd(fd)
    };
    end_with_the_master();
    match serve(std::path::Path::new(fmu), name, debug == "1", answers) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            say(format_args!("auv-fmu-host: instance '{name}': {e}"));
            ExitCode::from(1)
        }
    }
}

/// How often the watchdog of [`end_with_the_master`] looks at the parent.
const WATCH: std::time::Duration = std::time::Duration::from_millis(250);

/// Exit once the master is gone, even inside an FMU call that never returns. A master that
/// ends normally closes the pipe, which ends [`serve`]; one killed outright (SIGKILL) cannot,
/// and a host whose FMU hangs would then run on for good. A parent-death signal
/// (`PR_SET_PDEATHSIG`) is no answer: it fires when the *thread* that started the host ends,
/// and a Python master may start it from a thread that ends long before the session does. So a
/// thread watches the parent pid, which changes when the master dies (the host is re-parented).
/// Its unzipped FMU is left for the next run's sweep of dead pids' directories
/// (`crate::leftovers`).
fn end_with_the_master() {
    // SAFETY: getppid cannot fail; _exit ends the process without running anything of the
    // FMU's (whose call may be holding locks).
    let parent = unsafe { libc::getppid() };
    let watchdog = std::thread::Builder::new()
        .name("master-watch".into())
        .spawn(move || loop {
            std::thread::sleep(WATCH);
            if unsafe { libc::getppid() } != parent {
                unsafe { libc::_exit(3) }
            }
        });
    if let Err(e) = watchdog {
        say(format_args!(
            "auv-fmu-host: no watchdog for the master ({e}); it runs on if the master is killed"
        ));
    }
}

/// Load, greet, then answer until the master closes the pipe (the instance is freed, as in
/// process, when it is dropped).
fn serve(fmu: &std::path::Path, name: &str, debug: bool, mut out: File) -> io::Result<()> {
    let mut input = io::stdin().lock();
    let loaded = Fmu::load(fmu).and_then(|f| {
        let sim = f.simulator(name, debug)?;
        Ok((f, sim))
    });
    let mut hello = Frame::new(Vec::new(), OK);
    // Declared after the FMU, so dropped before it: the instance is freed before its library
    // is closed and its directory removed, as in process.
    let (_fmu, mut sim) = match loaded {
        Ok(l) => {
            hello.u32(super::PROTOCOL);
            out.write_all(hello.finish())?;
            l
        }
        Err(e) => {
            let mut f = Frame::new(hello.0, ERR);
            f.str(&format!("{e:#}"));
            return out.write_all(f.finish());
        }
    };
    let mut request = Vec::new();
    let mut buf = Vec::new();
    loop {
        let mut len = [0u8; 4];
        match input.read_exact(&mut len) {
            Ok(()) => {}
            Err(e) if e.kind() == io::ErrorKind::UnexpectedEof => return Ok(()),
            Err(e) => return Err(e),
        }
        request.resize(u32::from_le_bytes(len) as usize, 0);
        input.read_exact(&mut request)?;
        let mut answer = answer(&mut *sim, &request, buf)?;
        out.write_all(answer.finish())?;
        buf = answer.0;
    }
}

/// The answer to one request: [`OK`] and what the call returned, or [`ERR`] and its error.
fn answer(sim: &mut dyn Simulator, request: &[u8], buf: Vec<u8>) -> io::Result<Frame> {
    let mut b = Body::new(request);
    let mut ok = Frame::new(buf, OK);
    let r: Result<(), FmiError> = match b.u8()? {
        op::SET_DEBUG => sim.set_debug_logging(b.u8()? != 0),
        op::SETUP => {
            let (tolerance, start, stop) = (b.opt_f64()?, b.f64()?, b.opt_f64()?);
            sim.setup_experiment(tolerance, start, stop)
        }
        op::ENTER => sim.enter_initialization_mode(),
        op::EXIT => sim.exit_initialization_mode(),
        op::STEP => {
            let (t, h) = (b.f64()?, b.f64()?);
            sim.step(t, h).map(|o| codec::put_outcome(&mut ok, &o))
        }
        op::TERMINATE => sim.terminate(),
        op::RESET => sim.reset(),
        op::GET_NUMBERS => {
            let (wire, vrs) = (b.wire()?, b.u32s()?);
            let mut values = vec![0.0; b.u32()? as usize];
            sim.get_numbers(wire, &vrs, &mut values).map(|()| {
                ok.f64s(&values);
            })
        }
        op::SET_NUMBERS => {
            let (wire, vrs, values) = (b.wire()?, b.u32s()?, b.f64s()?);
            sim.set_numbers(wire, &vrs, &values)
        }
        op::SET_STRING => {
            let (wire, vr, value) = (b.wire()?, b.u32()?, b.str()?);
            sim.set_string(wire, vr, &value)
        }
        op::GET_STRING => sim.get_string(b.u32()?).map(|s| {
            ok.str(&s);
        }),
        op::SAVE => sim.save_state().map(|s| {
            ok.bytes(&s);
        }),
        op::RESTORE => sim.restore_state(b.bytes()?),
        op::DERIVATIVE => {
            let (unknowns, knowns, seed) = (b.u32s()?, b.u32s()?, b.f64s()?);
            let mut out = vec![0.0; b.u32()? as usize];
            sim.get_directional_derivative(&unknowns, &knowns, &seed, &mut out)
                .map(|()| {
                    ok.f64s(&out);
                })
        }
        other => {
            let msg = format!("unknown request {other}");
            return Err(io::Error::new(io::ErrorKind::InvalidData, msg));
        }
    };
    Ok(match r {
        Ok(()) => ok,
        Err(e) => {
            let mut f = Frame::new(ok.0, ERR);
            codec::put_error(&mut f, &e);
            f
        }
    })
}
