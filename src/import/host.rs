//! The process an isolated FMU runs in (`invsim fmu-host`, started by remote.rs): it loads the
//! FMU the importer unpacked (so that nothing is left behind when this process is killed),
//! makes one instance, says it is ready, then answers each request from stdin with one
//! call into the instance and a reply on stdout, until stdin ends. A crash, an abort or a hang
//! of the FMU ends this process only; the importer on the other end of the pipe reports it.

use super::instance::{Fmu, Instance, Interface};
use super::wire::{Answer, Mode, Ready, Reply, Request, bits, reals, receive, send};
use crate::error::ImportError;
use std::io::{BufReader, Write};
use std::path::Path;

/// Serve the FMU unpacked in the folder `path` (instantiated as `mode`, the words the importer
/// passes; named `name`; `echo`: its log messages to stderr as they come) over stdin and
/// stdout; the process's exit code.
pub fn serve(path: &Path, mode: &str, name: &str, echo: bool) -> i32 {
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let mode: Result<Mode, ImportError> = serde_json::from_str(mode)
        .map_err(|e| ImportError::Usage(format!("fmu-host --mode {mode}: {e}")));
    let opened = mode
        .and_then(|mode| Ok((mode, Fmu::open_unpacked(path)?)))
        .and_then(|(mode, fmu)| {
            let inst = match mode {
                Mode::CoSimulation => {
                    fmu.instantiate_for(Interface::CoSimulation, name, false, echo)
                }
                Mode::ModelExchange => {
                    fmu.instantiate_for(Interface::ModelExchange, name, false, echo)
                }
                Mode::Events { early } => fmu.instantiate_event_mode(name, early),
            }?;
            Ok((fmu, inst))
        });
    let (_fmu, mut inst) = match opened {
        Ok(v) => v,
        Err(e) => {
            let _ = send(
                &mut out,
                &Ready {
                    result: Err(e.to_string()),
                },
            );
            return 1;
        }
    };
    if send(&mut out, &Ready { result: Ok(()) }).is_err() {
        return 1;
    }
    let mut input = BufReader::new(std::io::stdin().lock());
    loop {
        let request: Request = match receive(&mut input) {
            Ok(Some(r)) => r,
            // The importer is done with the instance (or gone): free it and end.
            Ok(None) => return 0,
            Err(e) => {
                let _ = writeln!(std::io::stderr(), "invsim fmu-host: {e}");
                return 1;
            }
        };
        let reply = Reply {
            answer: answer(&mut inst, request).map_err(|e| e.to_string()),
        };
        if send(&mut out, &reply).is_err() {
            return 1;
        }
    }
}

/// One request carried out on the instance.
fn answer(inst: &mut Instance, request: Request) -> Result<Answer, ImportError> {
    use Request as R;
    let done = |r: Result<(), ImportError>| r.map(|_| Answer::Done);
    let f = f64::from_bits;
    match request {
        R::SaveState => done(inst.save_state()),
        R::RestoreState => done(inst.restore_state()),
        R::SetupExperiment {
            start,
            stop,
            tolerance,
        } => done(inst.setup_experiment_with(f(start), stop.map(f), tolerance.map(f))),
        R::EnterInitialization => done(inst.enter_initialization_mode()),
        R::ExitInitialization => done(inst.exit_initialization_mode()),
        R::Terminate => done(inst.terminate()),
        R::Reset => done(inst.reset()),
        R::DoStep { t, h } => inst
            .do_step_or_end(f(t), f(h))
            .map(|e| Answer::Ended(e.map(f64::to_bits))),
        R::DoStepEvents { t, h } => inst.do_step_events(f(t), f(h)).map(|s| Answer::StepEnd {
            ended: s.ended.map(f64::to_bits),
            event: s.event,
            early: s.early.map(f64::to_bits),
        }),
        R::EnterStepMode => done(inst.enter_step_mode()),
        R::GetReal(vrs) => inst.get_real(&vrs).map(|v| Answer::Reals(bits(&v))),
        R::GetInteger(vrs) => inst.get_integer(&vrs).map(Answer::Integers),
        R::GetBoolean(vrs) => inst.get_boolean(&vrs).map(Answer::Booleans),
        R::GetString(vrs) => inst.get_string(&vrs).map(Answer::Strings),
        R::GetBinary(vrs) => inst.get_binary(&vrs).map(Answer::Binaries),
        R::SetReal(vrs, v) => done(inst.set_real(&vrs, &reals(&v))),
        R::SetInteger(vrs, v) => done(inst.set_integer(&vrs, &v)),
        R::SetBoolean(vrs, v) => done(inst.set_boolean(&vrs, &v)),
        R::SetString(vrs, v) => done(inst.set_string(&vrs, &v)),
        R::SetBinary(vrs, v) => done(inst.set_binary(&vrs, &v)),
        R::SetRealInputDerivatives(vrs, v) => {
            done(inst.set_real_input_derivatives(&vrs, &reals(&v)))
        }
        R::GetRealOutputDerivatives(vrs) => inst
            .get_real_output_derivatives(&vrs)
            .map(|v| Answer::Reals(bits(&v))),
        R::GetDirectionalDerivative {
            unknowns,
            knowns,
            seed,
        } => {
            let mut out = vec![0.0; unknowns.len()];
            inst.get_directional_derivative(&unknowns, &knowns, &reals(&seed), &mut out)
                .map(|_| Answer::Reals(bits(&out)))
        }
        R::NewDiscreteStates => inst.new_discrete_states().map(|i| {
            Answer::EventInfo(
                [
                    i.new_discrete_states_needed != 0,
                    i.terminate_simulation != 0,
                    i.nominals_of_continuous_states_changed != 0,
                    i.values_of_continuous_states_changed != 0,
                    i.next_event_time_defined != 0,
                ],
                i.next_event_time.to_bits(),
            )
        }),
        R::GetEventIndicators(n) => {
            let mut z = vec![0.0; n];
            inst.get_event_indicators(&mut z)
                .map(|_| Answer::Reals(bits(&z)))
        }
        R::EnterEventMode => done(inst.enter_event_mode()),
        R::EnterContinuousTimeMode => done(inst.enter_continuous_time_mode()),
        R::CompletedIntegratorStep => inst
            .completed_integrator_step()
            .map(|(a, b)| Answer::Pair(a, b)),
        R::SetTime(t) => done(inst.set_time(f(t))),
        R::SetContinuousStates(x) => done(inst.set_continuous_states(&reals(&x))),
        R::GetContinuousStates(n) => {
            let mut x = vec![0.0; n];
            inst.get_continuous_states(&mut x)
                .map(|_| Answer::Reals(bits(&x)))
        }
        R::GetDerivatives(n) => {
            let mut dx = vec![0.0; n];
            inst.get_derivatives(&mut dx)
                .map(|_| Answer::Reals(bits(&dx)))
        }
    }
}
