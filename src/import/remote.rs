//! An FMU in a process of its own (`--isolate`): the binding an isolated instance calls through
//! sends each call to the child (`invsim fmu-host`, host.rs) over its stdin and reads the reply
//! from its stdout, waiting at most the timeout. A child that dies (a segmentation fault, an
//! abort) or does not answer in time ends the run with an error naming the FMU, the function
//! and the simulation time of the call; invsim itself goes on and writes the rows it has.

use super::binding::{Binding, Call, Experiment, StepEnd};
use super::library::EventInfo;
use super::wire::{Answer, Mode, Ready, Reply, Request, bits, reals, receive, send};
use crate::error::ImportError;
use crate::fmi_schema::api::Api;
use std::ffi::{CStr, CString, c_char, c_void};
use std::io::BufReader;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::Mutex;
use std::sync::mpsc::{Receiver, RecvTimeoutError, channel};
use std::time::Duration;

/// How isolated FMUs run: the executable that hosts them (this invsim) and how long one call
/// may take.
#[derive(Clone, Debug, PartialEq)]
pub struct Isolation {
    pub host: PathBuf,
    pub timeout: Duration,
}

impl Isolation {
    /// Hosted by the running invsim executable, each call given `timeout`.
    pub fn this_executable(timeout: Duration) -> Result<Isolation, ImportError> {
        let host = std::env::current_exe().map_err(|e| {
            ImportError::Usage(format!(
                "--isolate: cannot find the invsim executable to host the FMU in: {e}"
            ))
        })?;
        Ok(Isolation { host, timeout })
    }
}

/// How many times a call looks for its reply before it waits on the channel.
const SPIN: usize = 20_000;

/// The child and its pipes.
struct Link {
    child: Child,
    stdin: Option<ChildStdin>,
    replies: Receiver<Reply>,
    /// Why the child can take no more calls (it died or hung), once it is so.
    dead: Option<String>,
    /// The simulation time of the last call that named one.
    time: f64,
}

/// The binding of an isolated instance.
pub(super) struct RemoteBinding {
    api: Api,
    /// The instance and the FMU's model name, for messages ("wild (Stiff)", or "Stiff" where
    /// the instance is named after the model).
    model: String,
    timeout: Duration,
    link: Mutex<Link>,
    /// The strings of the last GetString, alive until the next one.
    strings: Mutex<Vec<CString>>,
}

impl RemoteBinding {
    /// Start the child for the FMU unpacked in `fmu` and wait for its instance.
    pub(super) fn spawn(
        iso: &Isolation,
        fmu: &Path,
        model: &str,
        api: Api,
        mode: Mode,
        name: &str,
        echo: bool,
    ) -> Result<RemoteBinding, ImportError> {
        let mode_json = serde_json::to_string(&mode).unwrap_or_default();
        let mut cmd = Command::new(&iso.host);
        cmd.arg("fmu-host")
            .arg(fmu)
            .arg("--mode")
            .arg(mode_json)
            .arg("--name")
            .arg(name)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit());
        if echo {
            cmd.arg("--echo");
        }
        let mut child = cmd.spawn().map_err(|e| {
            ImportError::Usage(format!(
                "--isolate: could not start {} to host {model}: {e}",
                iso.host.display()
            ))
        })?;
        let stdin = child.stdin.take();
        let stdout = child.stdout.take();
        let (tx, rx) = channel();
        let (ready_tx, ready_rx) = channel();
        if let Some(stdout) = stdout {
            std::thread::spawn(move || {
                let mut r = BufReader::new(stdout);
                match receive::<Ready>(&mut r) {
                    Ok(Some(ready)) => {
                        let _ = ready_tx.send(ready);
                    }
                    _ => return,
                }
                while let Ok(Some(reply)) = receive::<Reply>(&mut r) {
                    if tx.send(reply).is_err() {
                        return;
                    }
                }
            });
        }
        let who = if name == model {
            model.to_string()
        } else {
            format!("{name} ({model})")
        };
        let b = RemoteBinding {
            api,
            model: who,
            timeout: iso.timeout,
            link: Mutex::new(Link {
                child,
                stdin,
                replies: rx,
                dead: None,
                time: f64::NAN,
            }),
            strings: Mutex::new(Vec::new()),
        };
        let instantiate = match api {
            Api::Fmi2 => "fmi2Instantiate",
            Api::Fmi3 => "fmi3Instantiate",
        };
        match ready_rx.recv_timeout(iso.timeout) {
            Ok(Ready { result: Ok(()) }) => Ok(b),
            Ok(Ready { result: Err(e) }) => Err(ImportError::Remote(e)),
            Err(RecvTimeoutError::Timeout) => Err(b.fail(instantiate, false)),
            Err(RecvTimeoutError::Disconnected) => Err(b.fail(instantiate, true)),
        }
    }

    /// The error for a call to `function` that got no reply: the child died (`died`) or did not
    /// answer within the timeout (then it is stopped). Every later call gets it too.
    fn fail(&self, function: &str, died: bool) -> ImportError {
        let Ok(mut link) = self.link.lock() else {
            return ImportError::Remote(format!("{}: the FMU's process is lost", self.model));
        };
        let at = if link.time.is_finite() {
            format!(" at t = {} s", crate::error::time_text(&link.time))
        } else {
            String::new()
        };
        let message = if died {
            let how = wait_a_little(&mut link.child);
            format!(
                "{}: the FMU's process ended in {function}{at}: {how}; invsim was not taken \
                 down (--isolate), the run stops here",
                self.model
            )
        } else {
            let _ = link.child.kill();
            let _ = link.child.wait();
            format!(
                "{}: {function}{at} did not return within {} s (--fmu-timeout): the FMU's \
                 process was stopped and the run stops here",
                self.model,
                self.timeout.as_secs_f64()
            )
        };
        link.dead = Some(message.clone());
        ImportError::Remote(message)
    }

    /// Send `request` and wait for its answer.
    fn call(&self, request: Request) -> Result<Answer, ImportError> {
        let function = self.api_name(request.function());
        {
            let mut link = self.link.lock().map_err(|_| {
                ImportError::Remote(format!("{}: the FMU's process is lost", self.model))
            })?;
            if let Some(d) = &link.dead {
                return Err(ImportError::Remote(d.clone()));
            }
            if let Some(t) = request.time() {
                link.time = t;
            }
            let sent = match link.stdin.as_mut() {
                Some(w) => send(w, &request).is_ok(),
                None => false,
            };
            if sent {
                // A reply usually comes within tens of microseconds: look for it a while
                // before sleeping on the channel (a thread's wake-up costs about as much).
                for _ in 0..SPIN {
                    match link.replies.try_recv() {
                        Ok(reply) => return reply.answer.map_err(ImportError::Remote),
                        Err(std::sync::mpsc::TryRecvError::Empty) => std::hint::spin_loop(),
                        Err(std::sync::mpsc::TryRecvError::Disconnected) => break,
                    }
                }
                match link.replies.recv_timeout(self.timeout) {
                    Ok(reply) => return reply.answer.map_err(ImportError::Remote),
                    Err(RecvTimeoutError::Timeout) => {
                        drop(link);
                        return Err(self.fail(&function, false));
                    }
                    Err(RecvTimeoutError::Disconnected) => {}
                }
            }
        }
        Err(self.fail(&function, true))
    }

    /// `function` (FMI 2's word) in this FMU's API.
    fn api_name(&self, function: &str) -> String {
        match self.api {
            Api::Fmi2 => function.to_string(),
            Api::Fmi3 => fmi3_name(function),
        }
    }

    fn done(&self, request: Request) -> Result<(), ImportError> {
        self.call(request).map(|_| ())
    }

    /// The reals of an answer into `out`.
    fn reals_into(&self, request: Request, out: &mut [f64]) -> Result<(), ImportError> {
        match self.call(request)? {
            Answer::Reals(v) => {
                for (o, x) in out.iter_mut().zip(reals(&v)) {
                    *o = x;
                }
                Ok(())
            }
            other => Err(unexpected(&other)),
        }
    }
}

/// The FMI 3 function that does what FMI 2's `function` does (FMI 3 types its getters and
/// setters, renames a few functions and passes the experiment at initialisation).
fn fmi3_name(function: &str) -> String {
    let renamed = match function {
        "fmi2GetFMUstate" => "fmi3GetFMUState",
        "fmi2SetFMUstate" => "fmi3SetFMUState",
        "fmi2SetupExperiment" => "fmi3EnterInitializationMode",
        "fmi2GetReal" => "fmi3GetFloat64 (or GetFloat32)",
        "fmi2SetReal" => "fmi3SetFloat64 (or SetFloat32)",
        "fmi2GetInteger" => "an fmi3GetInt or GetUInt function",
        "fmi2SetInteger" => "an fmi3SetInt or SetUInt function",
        "fmi2NewDiscreteStates" => "fmi3UpdateDiscreteStates",
        "fmi2GetRealOutputDerivatives" => "fmi3GetOutputDerivatives",
        "fmi2GetDirectionalDerivative" => "fmi3GetDirectionalDerivative",
        other => return other.replacen("fmi2", "fmi3", 1),
    };
    renamed.to_string()
}

fn unexpected(a: &Answer) -> ImportError {
    ImportError::Remote(format!(
        "the FMU's process answered {a:?}, not what was asked"
    ))
}

/// How a child that closed its pipe ended, waiting up to a second for it.
fn wait_a_little(child: &mut Child) -> String {
    for _ in 0..100 {
        if let Ok(Some(status)) = child.try_wait() {
            return describe_exit(status);
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    let _ = child.kill();
    let _ = child.wait();
    "it closed its pipe and was stopped".into()
}

/// An exit status in words: the signal that ended the process, or its exit code.
fn describe_exit(status: std::process::ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if let Some(sig) = status.signal() {
            let name = match sig {
                4 => " (SIGILL, an illegal instruction)",
                6 => " (SIGABRT, the FMU aborted)",
                7 => " (SIGBUS, a bus error)",
                8 => " (SIGFPE, an arithmetic exception)",
                9 => " (SIGKILL)",
                11 => " (SIGSEGV, a segmentation fault)",
                _ => "",
            };
            return format!("it was killed by signal {sig}{name}");
        }
    }
    match status.code() {
        Some(c) => format!("it exited with code {c}"),
        None => "it ended".into(),
    }
}

impl Drop for RemoteBinding {
    fn drop(&mut self) {
        if let Ok(mut link) = self.link.lock() {
            // End of input: the child frees its instance and exits.
            link.stdin = None;
            for _ in 0..200 {
                if let Ok(Some(_)) = link.child.try_wait() {
                    return;
                }
                std::thread::sleep(Duration::from_millis(5));
            }
            let _ = link.child.kill();
            let _ = link.child.wait();
        }
    }
}

impl Binding for RemoteBinding {
    fn api(&self) -> Api {
        self.api
    }
    fn free(&self, _c: *mut c_void, _saved: &mut *mut c_void) {
        // The child frees its instance when its input ends (at drop).
    }
    fn save_state(&self, _k: &Call, saved: &mut *mut c_void) -> Result<(), ImportError> {
        self.done(Request::SaveState)?;
        // The state is the child's; the instance only needs to know one is kept.
        *saved = std::ptr::dangling_mut::<c_void>();
        Ok(())
    }
    fn restore_state(&self, _k: &Call, _saved: *mut c_void) -> Result<(), ImportError> {
        self.done(Request::RestoreState)
    }
    fn setup_experiment(&self, _k: &Call, e: &Experiment) -> Result<(), ImportError> {
        self.done(Request::SetupExperiment {
            start: e.start.to_bits(),
            stop: e.stop.map(f64::to_bits),
            tolerance: e.tolerance.map(f64::to_bits),
        })
    }
    fn enter_initialization(&self, _k: &Call, _e: &Experiment) -> Result<(), ImportError> {
        self.done(Request::EnterInitialization)
    }
    fn exit_initialization(&self, _k: &Call) -> Result<(), ImportError> {
        self.done(Request::ExitInitialization)
    }
    fn terminate(&self, _k: &Call) -> Result<(), ImportError> {
        self.done(Request::Terminate)
    }
    fn reset(&self, _k: &Call) -> Result<(), ImportError> {
        self.done(Request::Reset)
    }
    fn do_step(&self, _k: &Call, t: f64, h: f64) -> Result<Option<f64>, ImportError> {
        match self.call(Request::DoStep {
            t: t.to_bits(),
            h: h.to_bits(),
        })? {
            Answer::Ended(e) => Ok(e.map(f64::from_bits)),
            other => Err(unexpected(&other)),
        }
    }
    fn do_step_events(&self, _k: &Call, t: f64, h: f64) -> Result<StepEnd, ImportError> {
        match self.call(Request::DoStepEvents {
            t: t.to_bits(),
            h: h.to_bits(),
        })? {
            Answer::StepEnd {
                ended,
                event,
                early,
            } => Ok(StepEnd {
                ended: ended.map(f64::from_bits),
                event,
                early: early.map(f64::from_bits),
            }),
            other => Err(unexpected(&other)),
        }
    }
    fn enter_step_mode(&self, _k: &Call) -> Result<(), ImportError> {
        self.done(Request::EnterStepMode)
    }
    fn get_real(&self, _k: &Call, vrs: &[u32], out: &mut [f64]) -> Result<(), ImportError> {
        self.reals_into(Request::GetReal(vrs.to_vec()), out)
    }
    fn get_integer(&self, _k: &Call, vrs: &[u32], out: &mut [i64]) -> Result<(), ImportError> {
        match self.call(Request::GetInteger(vrs.to_vec()))? {
            Answer::Integers(v) => {
                out.iter_mut().zip(v).for_each(|(o, x)| *o = x);
                Ok(())
            }
            other => Err(unexpected(&other)),
        }
    }
    fn get_boolean(&self, _k: &Call, vrs: &[u32], out: &mut [bool]) -> Result<(), ImportError> {
        match self.call(Request::GetBoolean(vrs.to_vec()))? {
            Answer::Booleans(v) => {
                out.iter_mut().zip(v).for_each(|(o, x)| *o = x);
                Ok(())
            }
            other => Err(unexpected(&other)),
        }
    }
    fn get_string(
        &self,
        _k: &Call,
        vrs: &[u32],
        out: &mut [*const c_char],
    ) -> Result<(), ImportError> {
        let Answer::Strings(v) = self.call(Request::GetString(vrs.to_vec()))? else {
            return Err(ImportError::Remote("GetString: no strings".into()));
        };
        let kept: Vec<CString> = v
            .into_iter()
            .map(|s| CString::new(s.replace('\0', "")).unwrap_or_default())
            .collect();
        for (o, s) in out.iter_mut().zip(&kept) {
            *o = s.as_ptr();
        }
        if let Ok(mut strings) = self.strings.lock() {
            *strings = kept;
        }
        Ok(())
    }
    fn set_real(&self, _k: &Call, vrs: &[u32], v: &[f64]) -> Result<(), ImportError> {
        self.done(Request::SetReal(vrs.to_vec(), bits(v)))
    }
    fn set_integer(&self, _k: &Call, vrs: &[u32], v: &[i64]) -> Result<(), ImportError> {
        self.done(Request::SetInteger(vrs.to_vec(), v.to_vec()))
    }
    fn set_boolean(&self, _k: &Call, vrs: &[u32], v: &[bool]) -> Result<(), ImportError> {
        self.done(Request::SetBoolean(vrs.to_vec(), v.to_vec()))
    }
    fn set_string(&self, _k: &Call, vrs: &[u32], v: &[*const c_char]) -> Result<(), ImportError> {
        let texts = v
            .iter()
            .map(|&p| {
                if p.is_null() {
                    String::new()
                } else {
                    // SAFETY: the instance passes pointers to its own live CStrings.
                    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                }
            })
            .collect();
        self.done(Request::SetString(vrs.to_vec(), texts))
    }
    fn get_binary(&self, _k: &Call, vrs: &[u32], out: &mut [Vec<u8>]) -> Result<(), ImportError> {
        match self.call(Request::GetBinary(vrs.to_vec()))? {
            Answer::Binaries(v) => {
                out.iter_mut().zip(v).for_each(|(o, x)| *o = x);
                Ok(())
            }
            other => Err(unexpected(&other)),
        }
    }
    fn set_binary(&self, _k: &Call, vrs: &[u32], v: &[Vec<u8>]) -> Result<(), ImportError> {
        self.done(Request::SetBinary(vrs.to_vec(), v.to_vec()))
    }
    fn set_real_input_derivatives(
        &self,
        _k: &Call,
        vrs: &[u32],
        v: &[f64],
    ) -> Result<(), ImportError> {
        self.done(Request::SetRealInputDerivatives(vrs.to_vec(), bits(v)))
    }
    fn get_real_output_derivatives(
        &self,
        _k: &Call,
        vrs: &[u32],
        out: &mut [f64],
    ) -> Result<(), ImportError> {
        self.reals_into(Request::GetRealOutputDerivatives(vrs.to_vec()), out)
    }
    fn get_directional_derivative(
        &self,
        _k: &Call,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), ImportError> {
        let r = Request::GetDirectionalDerivative {
            unknowns: unknowns.to_vec(),
            knowns: knowns.to_vec(),
            seed: bits(seed),
        };
        self.reals_into(r, out)
    }
    fn new_discrete_states(&self, _k: &Call, info: &mut EventInfo) -> Result<(), ImportError> {
        match self.call(Request::NewDiscreteStates)? {
            Answer::EventInfo(flags, next) => {
                let i = |b: bool| std::ffi::c_int::from(b);
                info.new_discrete_states_needed = i(flags[0]);
                info.terminate_simulation = i(flags[1]);
                info.nominals_of_continuous_states_changed = i(flags[2]);
                info.values_of_continuous_states_changed = i(flags[3]);
                info.next_event_time_defined = i(flags[4]);
                info.next_event_time = f64::from_bits(next);
                Ok(())
            }
            other => Err(unexpected(&other)),
        }
    }
    fn get_event_indicators(&self, _k: &Call, z: &mut [f64]) -> Result<(), ImportError> {
        self.reals_into(Request::GetEventIndicators(z.len()), z)
    }
    fn enter_event_mode(&self, _k: &Call) -> Result<(), ImportError> {
        self.done(Request::EnterEventMode)
    }
    fn enter_continuous_time_mode(&self, _k: &Call) -> Result<(), ImportError> {
        self.done(Request::EnterContinuousTimeMode)
    }
    fn completed_integrator_step(&self, _k: &Call) -> Result<(bool, bool), ImportError> {
        match self.call(Request::CompletedIntegratorStep)? {
            Answer::Pair(a, b) => Ok((a, b)),
            other => Err(unexpected(&other)),
        }
    }
    fn set_time(&self, _k: &Call, t: f64) -> Result<(), ImportError> {
        self.done(Request::SetTime(t.to_bits()))
    }
    fn set_continuous_states(&self, _k: &Call, x: &[f64]) -> Result<(), ImportError> {
        self.done(Request::SetContinuousStates(bits(x)))
    }
    fn get_continuous_states(&self, _k: &Call, x: &mut [f64]) -> Result<(), ImportError> {
        self.reals_into(Request::GetContinuousStates(x.len()), x)
    }
    fn get_derivatives(&self, _k: &Call, dx: &mut [f64]) -> Result<(), ImportError> {
        self.reals_into(Request::GetDerivatives(dx.len()), dx)
    }
}

#[cfg(test)]
mod tests {
    use super::fmi3_name;

    #[test]
    fn an_fmi3_call_is_named_in_fmi3_words() {
        assert_eq!(fmi3_name("fmi2DoStep"), "fmi3DoStep");
        assert_eq!(fmi3_name("fmi2GetReal"), "fmi3GetFloat64 (or GetFloat32)");
        assert_eq!(
            fmi3_name("fmi2NewDiscreteStates"),
            "fmi3UpdateDiscreteStates"
        );
        assert_eq!(fmi3_name("fmi2GetFMUstate"), "fmi3GetFMUState");
    }
}
