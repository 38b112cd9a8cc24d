//! The histories of an inverse run as the CSV table `invsim inverse --out` writes (and the
//! browser explorer offers for download): time, the vehicle's states (12 of NPS AUV II; 15 of
//! REMUS 100, its actuators' own positions last), its inputs (the commands), the shaft
//! outputs, each loop's reference and error, and any sensitivities.

use super::Case;
use crate::analysis::sensitivity::Sensitivity;
use crate::inverse::InverseRun;

/// Column names and rows of the histories table (SI units).
pub fn history_table<const NX: usize, const NU: usize>(
    case: &Case,
    run: &InverseRun<NX, NU>,
    sens: &[Sensitivity<NX, NU>],
) -> (Vec<String>, Vec<Vec<f64>>) {
    let v = case.file.vehicle;
    let (state_names, input_names) = (v.state_names(), v.input_names());
    let mut names: Vec<String> = vec!["time".into()];
    names.extend(state_names.iter().map(|s| s.to_string()));
    names.extend(input_names.iter().map(|s| s.to_string()));
    names.extend(v.output_names().iter().map(|s| s.to_string()));
    for k in 1..=case.file.loops.len() {
        names.push(format!("loop{k}_reference"));
        names.push(format!("loop{k}_error"));
    }
    for sv in sens {
        for n in input_names.iter().chain(state_names.iter()) {
            names.push(format!("d_{n}_d_{}", sv.parameter));
        }
    }
    let rows: Vec<Vec<f64>> = run
        .samples
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let mut r = vec![s.t];
            r.extend(s.x.iter());
            r.extend(s.u.iter());
            r.extend(s.y.iter());
            for (rf, e) in run.references[i].iter().zip(&run.errors[i]) {
                r.push(*rf);
                r.push(*e);
            }
            for sv in sens {
                r.extend(sv.d_inputs[i].iter());
                r.extend(sv.d_states[i].iter());
            }
            r
        })
        .collect();
    (names, rows)
}
