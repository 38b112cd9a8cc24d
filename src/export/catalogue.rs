//! The FMUs this library exports, as the C APIs meet them: which model an instantiation's GUID
//! (FMI 3: instantiation token) and resources name, and the release of their descriptions when
//! the library is unloaded. The FMI runtime (src/fmi) serves any [`LiveInstance`] and names no
//! model; the C APIs' instantiate functions ask here.

use super::forward_fmu::ForwardFmu;
use super::inverse_fmu::{InverseFmu, Remus100InverseFmu};
use super::plant_inverse_fmu::PlantInverseFmu;
use super::remus_fmu::Remus100Fmu;
use super::trivial_fmu::TrivialFmu;
use crate::fmi::component::Component;
use crate::fmi::instance::{Instance, Sink};
use crate::fmi::live::LiveInstance;

/// Free every exported model's description (the registry calls this when the library is
/// unloaded and no instance or state is alive).
///
/// # Safety
/// No reference to a description may be used afterwards.
unsafe fn release_descriptions() {
    // SAFETY: the caller's guarantee.
    unsafe {
        super::forward_fmu::DESCRIBED.release();
        super::remus_fmu::release();
        super::inverse_table::release_cases();
        super::plant_table::release_plants();
        super::trivial_fmu::DESCRIBED.release();
    }
}

/// Hand [`release_descriptions`] to the registry's unload hook (once; descriptions exist only
/// after an instantiation asked for one).
fn register_release() {
    crate::fmi::registry::on_unload(release_descriptions);
}

/// The model a GUID (FMI 3: instantiation token) and resources name: NpsAuv, Trivial, the
/// inverse FMU of a plant case, else the inverse FMU of the case in the resources. On failure
/// the sink comes back with the reason, for the caller to log.
#[allow(clippy::type_complexity, clippy::too_many_arguments)]
pub fn new_model(
    function: &str,
    token: &str,
    name: &str,
    sink: Box<dyn Sink>,
    on: bool,
    guid: &str,
    resources: Option<&std::path::Path>,
    model_exchange: bool,
) -> Result<Box<dyn LiveInstance>, (Box<dyn Sink>, String)> {
    register_release();
    let forward = [
        ForwardFmu::described().guid.as_str(),
        Remus100Fmu::described().guid.as_str(),
    ];
    if model_exchange && !forward.contains(&guid) {
        return Err((
            sink,
            format!(
                "{function}: this FMU supports Co-Simulation only (instantiate it for Co-Simulation); NpsAuv and Remus100 offer Model Exchange"
            ),
        ));
    }
    let model: Box<dyn LiveInstance> = if guid == ForwardFmu::described().guid {
        Box::new(Instance::<ForwardFmu>::new_for(
            name,
            sink,
            on,
            ForwardFmu::described(),
            model_exchange,
        ))
    } else if guid == Remus100Fmu::described().guid {
        Box::new(Instance::<Remus100Fmu>::new_for(
            name,
            sink,
            on,
            Remus100Fmu::described(),
            model_exchange,
        ))
    } else if guid == TrivialFmu::described().guid {
        Box::new(Instance::<TrivialFmu>::new(
            name,
            sink,
            on,
            TrivialFmu::described(),
        ))
    } else {
        // The inverse FMU of the case in the resources: of a plant, else of the vehicle.
        let plant = super::plant_table::names_a_plant(resources);
        let described = if plant {
            PlantInverseFmu::described_for(resources)
        } else {
            match InverseFmu::described_for(resources) {
                // No case in the resources (or none given): the default inverse FMU of either
                // vehicle, by its GUID.
                Ok(d)
                    if d.guid != guid
                        && std::ptr::eq(d, InverseFmu::described())
                        && guid == Remus100InverseFmu::described().guid =>
                {
                    Ok(Remus100InverseFmu::described())
                }
                other => other,
            }
        };
        let d = match described {
            Ok(d) => d,
            Err(e) => return Err((sink, format!("{function}: {e}"))),
        };
        if guid != d.guid {
            let expected = if plant {
                format!(
                    "does not match the {} of these resources ({})",
                    d.info.model_name, d.guid
                )
            } else {
                format!(
                    "matches neither NpsAuv ({}) nor the {} of these resources ({})",
                    ForwardFmu::described().guid,
                    d.info.model_name,
                    d.guid
                )
            };
            return Err((
                sink,
                format!(
                    "{function}: {token} {guid} {expected}: the binary, the resources and modelDescription.xml do not belong together"
                ),
            ));
        }
        // The vehicle of the case the description was built for.
        let vehicle = d
            .spec
            .as_ref()
            .and_then(|s| s.downcast_ref::<super::inverse_table::CaseSpec>())
            .map(|s| s.case.file.vehicle);
        if plant {
            Box::new(Instance::<PlantInverseFmu>::new(name, sink, on, d))
        } else if vehicle == Some(crate::case::Vehicle::Remus100) {
            Box::new(Instance::<Remus100InverseFmu>::new(name, sink, on, d))
        } else {
            Box::new(Instance::<InverseFmu>::new(name, sink, on, d))
        }
    };
    Ok(model)
}
