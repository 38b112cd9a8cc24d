//! The histories of an inverse run as the CSV table `invsim inverse --out` writes (and the
//! browser explorer offers for download): time, the 12 states, the 6 inputs, the shaft
//! outputs, each loop's reference and error, and any sensitivities.

use super::Case;
use crate::analysis::sensitivity::Sensitivity;
use crate::inverse::InverseRun;
use crate::model::auv::{INPUT_NAMES, OUTPUT_NAMES, STATE_NAMES};

/// Column names and rows of the histories table (SI units).
pub fn history_table(
    case: &Case,
    run: &InverseRun<12, 6>,
    sens: &[Sensitivity],
) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut names: Vec<String> = vec!["time".into()];
    names.extend(STATE_NAMES.iter().map(|s| s.to_string()));
    names.extend(INPUT_NAMES.iter().map(|s| s.to_string()));
    names.extend(OUTPUT_NAMES.iter().map(|s| s.to_string()));
    for k in 1..=case.file.loops.len() {
        names.push(format!("loop{k}_reference"));
        names.push(format!("loop{k}_error"));
    }
    for sv in sens {
        for n in INPUT_NAMES.iter().chain(STATE_NAMES.iter()) {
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
