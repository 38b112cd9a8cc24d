//! Which reader a model description goes to: its fmiVersion picks FMI 2.0 (description2.rs) or
//! FMI 3.0 (description3.rs); both build the typed description of description.rs.

use super::description::ModelDescription;
use crate::error::ImportError;
use serde::Deserialize;

impl ModelDescription {
    /// Parse and check an FMI 2.0 or FMI 3.0 model description.
    pub fn parse(xml: &str) -> Result<Self, ImportError> {
        #[derive(Deserialize)]
        struct Version {
            #[serde(rename = "@fmiVersion")]
            fmi_version: String,
        }
        let version = quick_xml::de::from_str::<Version>(xml)
            .map(|v| v.fmi_version)
            .unwrap_or_default();
        if version.starts_with("3.") {
            super::description3::read(xml)
        } else {
            super::description2::read(xml)
        }
    }
}
