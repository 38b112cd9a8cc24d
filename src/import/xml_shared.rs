//! The XML elements FMI 2.0 and FMI 3.0 write alike (UnitDefinitions, DefaultExperiment, an
//! enumeration's Item), as quick-xml reads them, and their typed form.

use super::description::{BaseUnit, DefaultExperiment, Unit};
use serde::Deserialize;

#[derive(Deserialize, Debug)]
pub(super) struct RawUnits {
    #[serde(rename = "Unit", default)]
    pub(super) units: Vec<RawUnit>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawUnit {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "BaseUnit")]
    pub(super) base: Option<RawBase>,
    #[serde(rename = "DisplayUnit", default)]
    pub(super) display: Vec<RawDisplay>,
}

#[derive(Deserialize, Debug, Default)]
pub(super) struct RawBase {
    #[serde(rename = "@kg", default)]
    pub(super) kg: i32,
    #[serde(rename = "@m", default)]
    pub(super) m: i32,
    #[serde(rename = "@s", default)]
    pub(super) s: i32,
    #[serde(rename = "@A", default)]
    pub(super) a: i32,
    #[serde(rename = "@K", default)]
    pub(super) k: i32,
    #[serde(rename = "@mol", default)]
    pub(super) mol: i32,
    #[serde(rename = "@cd", default)]
    pub(super) cd: i32,
    #[serde(rename = "@rad", default)]
    pub(super) rad: i32,
    #[serde(rename = "@factor")]
    pub(super) factor: Option<f64>,
    #[serde(rename = "@offset")]
    pub(super) offset: Option<f64>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawDisplay {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "@factor")]
    pub(super) factor: Option<f64>,
    #[serde(rename = "@offset")]
    pub(super) offset: Option<f64>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawDefault {
    #[serde(rename = "@startTime")]
    pub(super) start: Option<f64>,
    #[serde(rename = "@stopTime")]
    pub(super) stop: Option<f64>,
    #[serde(rename = "@stepSize")]
    pub(super) step: Option<f64>,
    #[serde(rename = "@tolerance")]
    pub(super) tolerance: Option<f64>,
}

#[derive(Deserialize, Debug)]
pub(super) struct RawItem {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "@value")]
    pub(super) value: i32,
}

/// The units of a UnitDefinitions element (none where there is none).
pub(super) fn units(raw: Option<RawUnits>) -> Vec<Unit> {
    raw.map(|u| u.units)
        .unwrap_or_default()
        .into_iter()
        .map(|u| Unit {
            name: u.name,
            base: u.base.map(|b| BaseUnit {
                exponents: [b.kg, b.m, b.s, b.a, b.k, b.mol, b.cd, b.rad],
                factor: b.factor.unwrap_or(1.0),
                offset: b.offset.unwrap_or(0.0),
            }),
            display: u
                .display
                .into_iter()
                .map(|d| (d.name, d.factor.unwrap_or(1.0), d.offset.unwrap_or(0.0)))
                .collect(),
        })
        .collect()
}

/// The DefaultExperiment (every field absent where there is none).
pub(super) fn default_experiment(raw: Option<RawDefault>) -> DefaultExperiment {
    DefaultExperiment {
        start: raw.as_ref().and_then(|d| d.start),
        stop: raw.as_ref().and_then(|d| d.stop),
        step: raw.as_ref().and_then(|d| d.step),
        tolerance: raw.as_ref().and_then(|d| d.tolerance),
    }
}
