//! Input-output pairing: the gain matrix of the linearised vehicle at a straight-run trim, at
//! steady state or at a frequency, its relative gain array (RGA, Bristol), and the pairing whose
//! RGA elements are closest to 1 (each loop then sees about the gain it would see alone).

use crate::model::auv::{INPUT_NAMES, STATE_NAMES, State};
use crate::model::jacobian::linearise;
use crate::model::{AuvModel, Model, Propulsion};
use nalgebra::{Complex, DMatrix};

/// The result of a pairing analysis.
#[derive(Clone, Debug)]
pub struct Pairing {
    pub speed: f64,
    pub frequency: f64,
    pub outputs: Vec<usize>,
    pub inputs: Vec<usize>,
    /// `G[i][j]`: output i per input j.
    pub gain: DMatrix<Complex<f64>>,
    pub rga: DMatrix<Complex<f64>>,
    /// Recommended (output, input) pairs, as indices into `outputs` and `inputs`.
    pub pairs: Vec<(usize, usize)>,
    pub explanation: Vec<String>,
}

/// Propeller speed holding `speed` on a straight run [rad/s].
pub fn trim_n(model: &AuvModel<f64>, speed: f64) -> f64 {
    let c = &model.coeffs;
    match model.propulsion {
        Propulsion::Bilinear => c.alpha2.abs() * speed / (c.D * c.alpha1),
        Propulsion::Original => speed / c.k_eta,
    }
}

fn permutations(n: usize) -> Vec<Vec<usize>> {
    if n == 0 {
        return vec![vec![]];
    }
    let mut out = Vec::new();
    for p in permutations(n - 1) {
        for i in 0..=p.len() {
            let mut q = p.clone();
            q.insert(i, n - 1);
            out.push(q);
        }
    }
    out
}

/// Gain matrix, RGA and recommended pairing at `speed` [m/s] and `frequency` [rad/s] (0: steady
/// state) for the given output states and actuators (square).
pub fn pairing(
    model: &AuvModel<f64>,
    speed: f64,
    frequency: f64,
    outputs: &[usize],
    inputs: &[usize],
) -> Result<Pairing, String> {
    if outputs.len() != inputs.len() || outputs.is_empty() {
        return Err(format!(
            "pairing needs as many outputs as inputs ({} and {})",
            outputs.len(),
            inputs.len()
        ));
    }
    if !(speed.is_finite() && speed > 0.0 && frequency.is_finite() && frequency >= 0.0) {
        return Err(format!(
            "speed {speed} m/s and frequency {frequency} rad/s: expected speed > 0, frequency >= 0"
        ));
    }
    let mut x = State::zeros();
    x[0] = speed;
    let mut u = model.default_input();
    u[4] = trim_n(model, speed);
    if u[4].abs() > model.actuators.max[4] {
        return Err(format!(
            "{speed} m/s needs n = {:.1} rpm, beyond the limit",
            u[4] * 60.0 / std::f64::consts::TAU
        ));
    }
    let (a, b) = linearise(model, &x, &u).map_err(|e| e.to_string())?;
    // Keep the states that feed back on the dynamics: drop the positions, then, repeatedly,
    // every state no kept state's derivative depends on (the heading, when it only integrates r).
    let mut keep: Vec<usize> = (0..12).filter(|&j| !model.drifts(j)).collect();
    loop {
        let drop = keep.iter().copied().find(|&j| {
            !(frequency > 0.0 && outputs.contains(&j)) && keep.iter().all(|&i| a[(i, j)] == 0.0)
        });
        match drop {
            Some(j) => keep.retain(|&k| k != j),
            None => break,
        }
    }
    for &o in outputs {
        if !keep.contains(&o) {
            return Err(format!(
                "{} has no steady-state gain (it integrates a rate); pair its rate instead, or give a frequency",
                STATE_NAMES[o]
            ));
        }
    }
    let n = keep.len();
    let jw = Complex::new(0.0, frequency);
    let m = DMatrix::<Complex<f64>>::from_fn(n, n, |i, j| {
        let d = if i == j { jw } else { Complex::new(0.0, 0.0) };
        d - Complex::new(a[(keep[i], keep[j])], 0.0)
    });
    let bm = DMatrix::<Complex<f64>>::from_fn(n, inputs.len(), |i, j| {
        Complex::new(b[(keep[i], inputs[j])], 0.0)
    });
    let sol = m.lu().solve(&bm).ok_or(
        "the linearised vehicle has no finite gain here (a pure integrator at this frequency)",
    )?;
    let gain = DMatrix::<Complex<f64>>::from_fn(outputs.len(), inputs.len(), |i, j| {
        let row = keep.iter().position(|&k| k == outputs[i]).unwrap_or(0);
        sol[(row, j)]
    });
    let gmax = gain.iter().map(|g| g.norm()).fold(0.0, f64::max);
    for (i, &o) in outputs.iter().enumerate() {
        let row = (0..inputs.len())
            .map(|j| gain[(i, j)].norm())
            .fold(0.0, f64::max);
        if row <= 1e-9 * gmax {
            return Err(format!(
                "{} has no useful gain from these inputs {} (largest {row:.1e} against {gmax:.1e}): a rate whose angle has a restoring moment settles back to 0; pair it at a frequency",
                STATE_NAMES[o],
                if frequency > 0.0 {
                    "at this frequency"
                } else {
                    "at steady state"
                }
            ));
        }
    }
    let inv = gain.clone().try_inverse().ok_or_else(|| {
        "the gain matrix is singular: some output has no (independent) gain from these inputs at this frequency (rates have no steady-state gain: use a frequency)".to_string()
    })?;
    let rga = DMatrix::<Complex<f64>>::from_fn(outputs.len(), inputs.len(), |i, j| {
        gain[(i, j)] * inv[(j, i)]
    });
    let pairs = best_pairing(&rga)?;
    let explanation = explain(&pairs, &rga, outputs, inputs);
    Ok(Pairing {
        speed,
        frequency,
        outputs: outputs.to_vec(),
        inputs: inputs.to_vec(),
        gain,
        rga,
        pairs,
        explanation,
    })
}

/// The pairing (output i, input j) whose RGA elements are all positive and nearest 1.
fn best_pairing(rga: &DMatrix<Complex<f64>>) -> Result<Vec<(usize, usize)>, String> {
    let mut best: Option<(f64, Vec<usize>)> = None;
    for p in permutations(rga.nrows()) {
        if (0..p.len()).any(|i| rga[(i, p[i])].re <= 0.0) {
            continue;
        }
        let score: f64 = (0..p.len())
            .map(|i| (rga[(i, p[i])] - Complex::new(1.0, 0.0)).norm())
            .sum();
        if best.as_ref().is_none_or(|b| score < b.0) {
            best = Some((score, p));
        }
    }
    let (_, perm) = best
        .ok_or("no pairing has all its RGA elements positive: decentralised loops would fight")?;
    Ok(perm.iter().enumerate().map(|(i, &j)| (i, j)).collect())
}

/// Why each pair: its RGA element and the other inputs' for the same output.
fn explain(
    pairs: &[(usize, usize)],
    rga: &DMatrix<Complex<f64>>,
    outputs: &[usize],
    inputs: &[usize],
) -> Vec<String> {
    let mut explanation = Vec::new();
    for &(i, j) in pairs {
        let l = rga[(i, j)];
        let others: Vec<String> = (0..inputs.len())
            .filter(|&k| k != j)
            .map(|k| format!("{} {:.3}", INPUT_NAMES[inputs[k]], rga[(i, k)].norm()))
            .collect();
        explanation.push(format!(
            "{} <- {}: RGA {:.3}{:+.3}i, so this loop sees {} the gain it would see alone ({}); the other inputs' RGA elements for {}: {}",
            STATE_NAMES[outputs[i]],
            INPUT_NAMES[inputs[j]],
            l.re,
            l.im,
            if (l - Complex::new(1.0, 0.0)).norm() < 0.1 { "almost exactly" } else { "roughly" },
            if (l - Complex::new(1.0, 0.0)).norm() < 0.1 { "little interaction" } else { "some interaction" },
            STATE_NAMES[outputs[i]],
            others.join(", ")
        ));
    }
    explanation
}
