//! A fixed-step Jacobi master for a system of connected FMUs: every communication step, all
//! connected outputs are read, then all inputs set, then every FMU steps. Where the source
//! provides output derivatives and the target can interpolate inputs, the derivatives are passed
//! on (first-order hold). Unconnected inputs keep their start values. Errors name the component
//! and variable.

use super::description::Kind;
use super::instance::{Fmu, Instance};
use super::simulate::{Results, apply_start, parse_start, settable_in_instantiated};
use super::system::System;
use crate::error::ImportError;

/// Settings of a co-simulation run (unset: the system's, then 0 / the first FMU's stop / 0.1).
#[derive(Clone, Debug, Default)]
pub struct CosimOptions {
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub step: Option<f64>,
    /// Pass output derivatives on where both sides can (default true).
    pub hold_only: bool,
    /// component.variable names to record (default: every output of every component).
    pub outputs: Option<Vec<String>>,
}

struct Link {
    from: (usize, u32),
    to: (usize, u32),
    derivative: bool,
}

/// Run `system`; returns the recorded results and the master's log lines.
pub fn cosim(system: &System, o: &CosimOptions) -> Result<(Results, Vec<String>), ImportError> {
    let mut log = Vec::new();
    let fmus: Vec<Fmu> = system
        .components
        .iter()
        .map(|c| {
            Fmu::open(&c.source)
                .map_err(|e| ImportError::Usage(format!("component '{}': {e}", c.name)))
        })
        .collect::<Result<_, _>>()?;
    let index = |name: &str| {
        system
            .components
            .iter()
            .position(|c| c.name == name)
            .ok_or_else(|| {
                ImportError::Usage(format!("connection names an unknown component '{name}'"))
            })
    };
    let mut links = Vec::new();
    for c in &system.connections {
        let (fi, ti) = (index(&c.from.0)?, index(&c.to.0)?);
        let fv = fmus[fi].md.variable(&c.from.1).ok_or_else(|| {
            ImportError::Usage(format!(
                "component '{}' has no variable '{}'",
                c.from.0, c.from.1
            ))
        })?;
        let tv = fmus[ti].md.variable(&c.to.1).ok_or_else(|| {
            ImportError::Usage(format!(
                "component '{}' has no variable '{}'",
                c.to.0, c.to.1
            ))
        })?;
        if fv.causality != "output" {
            return Err(ImportError::Usage(format!(
                "{}.{} is not an output",
                c.from.0, c.from.1
            )));
        }
        if tv.causality != "input" {
            return Err(ImportError::Usage(format!(
                "{}.{} is not an input",
                c.to.0, c.to.1
            )));
        }
        if fv.kind != Kind::Real || tv.kind != Kind::Real {
            return Err(ImportError::Usage(format!(
                "{}.{} -> {}.{}: only Real connections are supported",
                c.from.0, c.from.1, c.to.0, c.to.1
            )));
        }
        let derivative = !o.hold_only
            && fmus[fi].md.cs.max_output_derivative_order >= 1
            && fmus[ti].md.cs.interpolate_inputs;
        if derivative {
            log.push(format!(
                "{}.{} -> {}.{}: output derivatives passed on (first-order hold)",
                c.from.0, c.from.1, c.to.0, c.to.1
            ));
        }
        links.push(Link {
            from: (fi, fv.vr),
            to: (ti, tv.vr),
            derivative,
        });
    }
    let start = o.start.or(system.start).unwrap_or(0.0);
    let stop = o
        .stop
        .or(system.stop)
        .or(fmus.first().and_then(|f| f.md.default.stop))
        .unwrap_or(start + 1.0);
    let h = o.step.or(system.step).unwrap_or(0.1);
    if !(h.is_finite() && h > 0.0 && stop.is_finite() && stop >= start) {
        return Err(ImportError::Usage(format!(
            "step {h}, start {start}, stop {stop}: expected a step > 0 and stop >= start"
        )));
    }

    let mut insts: Vec<Instance> = Vec::new();
    for (c, f) in system.components.iter().zip(&fmus) {
        let mut i = f.instantiate(&c.name, false, false)?;
        i.setup_experiment(start, Some(stop))?;
        for (p, text) in &c.parameters {
            let v = f.md.variable(p).ok_or_else(|| {
                ImportError::Usage(format!("component '{}' has no parameter '{p}'", c.name))
            })?;
            if settable_in_instantiated(v) {
                apply_start(&mut i, v, &parse_start(&f.md, v, text)?)?;
            }
        }
        i.enter_initialization_mode()?;
        for (p, text) in &c.parameters {
            if let Some(v) = f.md.variable(p)
                && !settable_in_instantiated(v)
            {
                apply_start(&mut i, v, &parse_start(&f.md, v, text)?)?;
            }
        }
        insts.push(i);
    }
    // Initial exchange in initialisation mode, then leave it.
    exchange(&mut insts, &links, false)?;
    for i in insts.iter_mut() {
        i.exit_initialization_mode()?;
    }

    let mut recorded: Vec<(usize, u32, String)> = Vec::new();
    match &o.outputs {
        Some(names) => {
            for n in names {
                let (c, v) = n.split_once('.').ok_or_else(|| {
                    ImportError::Usage(format!("--outputs '{n}': expected component.variable"))
                })?;
                let ci = index(c)?;
                let var = fmus[ci].md.variable(v).ok_or_else(|| {
                    ImportError::Usage(format!("component '{c}' has no variable '{v}'"))
                })?;
                recorded.push((ci, var.vr, n.clone()));
            }
        }
        None => {
            for (ci, f) in fmus.iter().enumerate() {
                for v in
                    f.md.variables
                        .iter()
                        .filter(|v| v.causality == "output" && v.kind == Kind::Real)
                {
                    recorded.push((
                        ci,
                        v.vr,
                        format!("{}.{}", system.components[ci].name, v.name),
                    ));
                }
            }
        }
    }
    let mut names = vec!["time".to_string()];
    names.extend(recorded.iter().map(|r| r.2.clone()));
    let mut rows = Vec::new();
    let sample =
        |insts: &mut Vec<Instance>, t: f64, rows: &mut Vec<Vec<f64>>| -> Result<(), ImportError> {
            let mut row = vec![t];
            for (ci, vr, _) in &recorded {
                row.push(insts[*ci].get_real(&[*vr])?[0]);
            }
            rows.push(row);
            Ok(())
        };
    sample(&mut insts, start, &mut rows)?;
    let mut k: u64 = 0;
    let mut t = start;
    while t < stop && (stop - t) > 1e-9 * stop.abs().max(1.0) {
        exchange(&mut insts, &links, true)?;
        let next = (start + (k + 1) as f64 * h).min(stop);
        for i in insts.iter_mut() {
            i.do_step(t, next - t)?;
        }
        k += 1;
        t = next;
        sample(&mut insts, t, &mut rows)?;
    }
    for i in insts.iter_mut() {
        i.terminate()?;
    }
    Ok((Results { names, rows }, log))
}

/// Jacobi exchange: read every connected output (and derivative), then set every input.
fn exchange(insts: &mut [Instance], links: &[Link], derivatives: bool) -> Result<(), ImportError> {
    let mut values = Vec::with_capacity(links.len());
    for l in links {
        let v = insts[l.from.0].get_real(&[l.from.1])?[0];
        let d = if derivatives && l.derivative {
            Some(insts[l.from.0].get_real_output_derivatives(&[l.from.1])?[0])
        } else {
            None
        };
        values.push((v, d));
    }
    for (l, (v, d)) in links.iter().zip(values) {
        insts[l.to.0].set_real(&[l.to.1], &[v])?;
        if let Some(d) = d {
            insts[l.to.0].set_real_input_derivatives(&[l.to.1], &[d])?;
        }
    }
    Ok(())
}
