//! Co-simulation systems read from SSP (an .ssp archive or a SystemStructure.ssd: components,
//! connections, parameter bindings, default experiment), from libcosim's OspSystemStructure.xml,
//! or from a short JSON system file (see [`System::load_json`]). XML elements are matched by
//! local name, whatever their namespace prefix.

use crate::error::ImportError;
use crate::import::archive::{MAX_UNPACKED, TempDir, unpack};
use quick_xml::events::{BytesStart, Event};
use std::path::{Path, PathBuf};

/// One component: a name, its FMU and its parameter values (name, value text).
#[derive(Clone, Debug, PartialEq)]
pub struct ComponentSpec {
    pub name: String,
    pub source: PathBuf,
    pub parameters: Vec<(String, String)>,
    /// The interface to run it through (default: Co-Simulation where its FMU offers it, else
    /// Model Exchange, integrated by the master).
    pub interface: Option<crate::import::instance::Interface>,
}

/// A connection from an output to an input: (component, variable) pairs.
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub from: (String, String),
    pub to: (String, String),
    /// The input takes its source's value from before this communication point's exchange (a
    /// declared delay of one step, which breaks an algebraic loop).
    pub delay: bool,
}

/// A system of connected FMUs.
#[derive(Debug)]
pub struct System {
    pub name: String,
    pub components: Vec<ComponentSpec>,
    pub connections: Vec<Connection>,
    pub start: Option<f64>,
    pub stop: Option<f64>,
    pub step: Option<f64>,
    /// The unpacked .ssp, kept while the system lives.
    _dir: Option<TempDir>,
}

fn err(path: &Path, m: impl Into<String>) -> ImportError {
    ImportError::Archive {
        path: path.to_path_buf(),
        message: m.into(),
    }
}

fn attr(e: &BytesStart, name: &str) -> Option<String> {
    e.attributes().flatten().find_map(|a| {
        let key = a.key.local_name();
        if key.as_ref() == name {
            Some(
                a.value
                    .replace("&amp;", "&")
                    .replace("&lt;", "<")
                    .replace("&gt;", ">")
                    .replace("&quot;", "\""),
            )
        } else {
            None
        }
    })
}

fn local(e: &BytesStart) -> String {
    e.local_name().as_ref().to_string()
}

impl System {
    fn empty(name: &str) -> System {
        System {
            name: name.to_string(),
            components: Vec::new(),
            connections: Vec::new(),
            start: None,
            stop: None,
            step: None,
            _dir: None,
        }
    }

    /// Read a system from an .ssp, a .ssd, an OspSystemStructure.xml or a .json system file.
    pub fn load(path: &Path) -> Result<System, ImportError> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext == "json" {
            let text = std::fs::read_to_string(path).map_err(|e| err(path, e.to_string()))?;
            return Self::load_json(path, &text);
        }
        if ext == "ssp" {
            let dir = unpack(path, MAX_UNPACKED)?;
            let ssd = dir.path.join("SystemStructure.ssd");
            if !ssd.exists() {
                return Err(err(path, "no SystemStructure.ssd at the root of the .ssp"));
            }
            let mut s = Self::load_ssd(&ssd)?;
            s._dir = Some(dir);
            return Ok(s);
        }
        let text = std::fs::read_to_string(path).map_err(|e| err(path, e.to_string()))?;
        if text.contains("OspSystemStructure") {
            Self::load_osp(path, &text)
        } else {
            Self::load_ssd(path)
        }
    }

    /// A JSON system file: FMU paths relative to the file, parameters as numbers, booleans or
    /// text (display units and Enumeration item names accepted), connections as
    /// `"component.output -> component.input"` or `{"from": .., "to": .., "delay": true}`; a
    /// component's `"interface"` is `"co-simulation"` or `"model-exchange"` (default: the
    /// first its FMU offers of these):
    ///
    /// ```json
    /// {
    ///   "name": "guided",
    ///   "start": 0, "stop": 60, "step": 0.1,
    ///   "components": [
    ///     {"name": "guidance", "fmu": "Guidance.fmu", "parameters": {"amplitude": "20deg"}},
    ///     {"name": "inverse", "fmu": "NpsAuvInverse-paper-5.2a-guided.fmu"},
    ///     {"name": "forward", "fmu": "NpsAuv.fmu", "interface": "model-exchange"}
    ///   ],
    ///   "connections": [
    ///     "guidance.psi -> inverse.loop2_reference_input",
    ///     "inverse.delta_r -> forward.delta_r"
    ///   ]
    /// }
    /// ```
    pub fn load_json(path: &Path, text: &str) -> Result<System, ImportError> {
        let raw: RawSystem = serde_json::from_str(text).map_err(|e| {
            err(
                path,
                format!(
                    "not a system file: {e} (expected {{\"components\": [{{\"name\": .., \"fmu\": ..}}], \"connections\": [\"a.y -> b.u\"]}})"
                ),
            )
        })?;
        let base = path.parent().unwrap_or(Path::new("."));
        let mut sys = System::empty(if raw.name.is_empty() {
            path.file_stem()
                .and_then(|s| s.to_str())
                .unwrap_or("system")
        } else {
            &raw.name
        });
        (sys.start, sys.stop, sys.step) = (raw.start, raw.stop, raw.step);
        for c in raw.components {
            if sys.components.iter().any(|x| x.name == c.name) {
                return Err(err(path, format!("component '{}' is named twice", c.name)));
            }
            sys.components.push(json_component(path, base, c)?);
        }
        for c in raw.connections {
            sys.connections.push(json_connection(path, c)?);
        }
        Ok(sys)
    }

    fn load_ssd(path: &Path) -> Result<System, ImportError> {
        let text = std::fs::read_to_string(path).map_err(|e| err(path, e.to_string()))?;
        let base = path.parent().unwrap_or(Path::new("."));
        let mut r = quick_xml::Reader::from_str(&text);
        let mut sys = System::empty("");
        let mut param: Option<String> = None;
        loop {
            let ev = r
                .read_event()
                .map_err(|e| err(path, format!("malformed XML: {e}")))?;
            let (e, _empty) = match &ev {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::Eof => break,
                _ => continue,
            };
            match local(&e).as_str() {
                "SystemStructureDescription" => sys.name = attr(&e, "name").unwrap_or_default(),
                "Component" => {
                    let name =
                        attr(&e, "name").ok_or_else(|| err(path, "a Component without a name"))?;
                    let source = attr(&e, "source")
                        .ok_or_else(|| err(path, format!("Component '{name}' has no source")))?;
                    let source = source.strip_prefix("file:").unwrap_or(&source).to_string();
                    sys.components.push(ComponentSpec {
                        name,
                        source: base.join(source),
                        parameters: Vec::new(),
                        interface: None,
                    });
                }
                "Parameter" => param = attr(&e, "name"),
                "Real" | "Integer" | "Boolean" | "String" | "Enumeration" => {
                    if let (Some(p), Some(v)) = (param.take(), attr(&e, "value")) {
                        let c = sys.components.last_mut().ok_or_else(|| {
                            err(path, format!("parameter '{p}' outside a Component"))
                        })?;
                        c.parameters.push((p, v));
                    }
                }
                "Connection" => {
                    let g = |k: &str| {
                        attr(&e, k).ok_or_else(|| err(path, format!("a Connection without {k}")))
                    };
                    sys.connections.push(Connection {
                        from: (g("startElement")?, g("startConnector")?),
                        to: (g("endElement")?, g("endConnector")?),
                        delay: false,
                    });
                }
                "DefaultExperiment" => {
                    sys.start = attr(&e, "startTime").and_then(|v| v.parse().ok());
                    sys.stop = attr(&e, "stopTime").and_then(|v| v.parse().ok());
                }
                _ => {}
            }
        }
        Ok(sys)
    }

    fn load_osp(path: &Path, text: &str) -> Result<System, ImportError> {
        let base = path.parent().unwrap_or(Path::new("."));
        let mut r = quick_xml::Reader::from_str(text);
        let mut sys = System::empty("OspSystemStructure");
        let mut initial: Option<String> = None;
        let mut pending: Vec<(String, String)> = Vec::new();
        let mut text_of: Option<String> = None;
        loop {
            let ev = r
                .read_event()
                .map_err(|e| err(path, format!("malformed XML: {e}")))?;
            match &ev {
                Event::Start(e) | Event::Empty(e) => match local(e).as_str() {
                    "Simulator" => {
                        let name = attr(e, "name")
                            .ok_or_else(|| err(path, "a Simulator without a name"))?;
                        let source = attr(e, "source").ok_or_else(|| {
                            err(path, format!("Simulator '{name}' has no source"))
                        })?;
                        sys.components.push(ComponentSpec {
                            name,
                            source: base.join(source),
                            parameters: Vec::new(),
                            interface: None,
                        });
                    }
                    "InitialValue" => initial = attr(e, "variable"),
                    "Real" | "Integer" | "Boolean" | "String" => {
                        if let (Some(p), Some(v)) = (initial.take(), attr(e, "value")) {
                            let c = sys.components.last_mut().ok_or_else(|| {
                                err(path, format!("initial value '{p}' outside a Simulator"))
                            })?;
                            c.parameters.push((p, v));
                        }
                    }
                    "Variable" => {
                        let s = attr(e, "simulator")
                            .ok_or_else(|| err(path, "a connection Variable without simulator"))?;
                        let n = attr(e, "name")
                            .ok_or_else(|| err(path, "a connection Variable without name"))?;
                        pending.push((s, n));
                        if pending.len() == 2 {
                            let to = pending.pop().unwrap_or_default();
                            let from = pending.pop().unwrap_or_default();
                            sys.connections.push(Connection {
                                from,
                                to,
                                delay: false,
                            });
                        }
                    }
                    "StartTime" | "BaseStepSize" | "StopTime" => text_of = Some(local(e)),
                    _ => {}
                },
                Event::Text(t) => {
                    if let Some(which) = text_of.take() {
                        let v: Option<f64> = t.trim().parse().ok();
                        match which.as_str() {
                            "StartTime" => sys.start = v,
                            "BaseStepSize" => sys.step = v,
                            _ => sys.stop = v,
                        }
                    }
                }
                Event::End(e) if e.local_name().as_ref() == "VariableConnection" => pending.clear(),
                Event::Eof => break,
                _ => {}
            }
        }
        Ok(sys)
    }
}

/// The serde form of a JSON system file.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSystem {
    #[serde(default)]
    name: String,
    start: Option<f64>,
    stop: Option<f64>,
    step: Option<f64>,
    components: Vec<RawComponent>,
    #[serde(default)]
    connections: Vec<RawConnection>,
}
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RawComponent {
    name: String,
    fmu: PathBuf,
    #[serde(default)]
    parameters: serde_json::Map<String, serde_json::Value>,
    interface: Option<String>,
}
#[derive(serde::Deserialize)]
#[serde(untagged)]
enum RawConnection {
    Text(String),
    Full {
        from: String,
        to: String,
        #[serde(default)]
        delay: bool,
    },
}

/// One component of a JSON system file, its FMU's path taken from the file's folder `base`.
fn json_component(path: &Path, base: &Path, c: RawComponent) -> Result<ComponentSpec, ImportError> {
    let mut parameters = Vec::new();
    for (k, v) in c.parameters {
        let text = match v {
            serde_json::Value::String(s) => s,
            serde_json::Value::Number(n) => n.to_string(),
            serde_json::Value::Bool(b) => b.to_string(),
            other => {
                return Err(err(
                    path,
                    format!(
                        "component '{}', parameter '{k}' = {other}: expected a number, true/false or text",
                        c.name
                    ),
                ));
            }
        };
        parameters.push((k, text));
    }
    let interface = match c.interface.as_deref() {
        None => None,
        Some("co-simulation") => Some(crate::import::instance::Interface::CoSimulation),
        Some("model-exchange") => Some(crate::import::instance::Interface::ModelExchange),
        Some(other) => {
            return Err(err(
                path,
                format!(
                    "component '{}', interface '{other}': expected co-simulation or model-exchange",
                    c.name
                ),
            ));
        }
    };
    Ok(ComponentSpec {
        name: c.name,
        source: base.join(c.fmu),
        parameters,
        interface,
    })
}

/// One connection of a JSON system file: "a.y -> b.u", or {"from", "to", "delay"}.
fn json_connection(path: &Path, c: RawConnection) -> Result<Connection, ImportError> {
    let split = |end: &str, what: &str| -> Result<(String, String), ImportError> {
        end.trim()
            .split_once('.')
            .map(|(a, b)| (a.trim().to_string(), b.trim().to_string()))
            .filter(|(a, b)| !a.is_empty() && !b.is_empty())
            .ok_or_else(|| {
                err(
                    path,
                    format!(
                        "connection {what} '{}': expected component.variable",
                        end.trim()
                    ),
                )
            })
    };
    let (from, to, delay) = match c {
        RawConnection::Text(t) => {
            let (a, b) = t.split_once("->").ok_or_else(|| {
                err(
                    path,
                    format!("connection '{t}': expected \"component.output -> component.input\""),
                )
            })?;
            (split(a, "source")?, split(b, "target")?, false)
        }
        RawConnection::Full { from, to, delay } => {
            (split(&from, "source")?, split(&to, "target")?, delay)
        }
    };
    Ok(Connection { from, to, delay })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(text: &str) -> Result<System, ImportError> {
        System::load_json(Path::new("/sys/x.json"), text)
    }

    #[test]
    fn reads_a_json_system() {
        let s = load(
            r#"{"stop": 5, "components": [
                {"name": "a", "fmu": "A.fmu", "parameters": {"k": 2, "on": true, "m": "Fast"}},
                {"name": "b", "fmu": "/abs/B.fmu"}],
              "connections": ["a.y -> b.u", {"from": "b.y", "to": "a.u", "delay": true}]}"#,
        )
        .unwrap();
        assert_eq!(s.name, "x");
        assert_eq!(s.stop, Some(5.0));
        assert_eq!(s.components[0].source, Path::new("/sys/A.fmu"));
        assert_eq!(s.components[1].source, Path::new("/abs/B.fmu"));
        assert_eq!(
            s.components[0].parameters,
            vec![
                ("k".into(), "2".into()),
                ("m".into(), "Fast".into()),
                ("on".into(), "true".into())
            ]
        );
        assert_eq!(
            s.connections[0],
            Connection {
                from: ("a".into(), "y".into()),
                to: ("b".into(), "u".into()),
                delay: false
            }
        );
        assert!(s.connections[1].delay);
    }

    #[test]
    fn json_errors_name_what_is_wrong() {
        let e = |t: &str| load(t).unwrap_err().to_string();
        let m = e(r#"{"components": [{"name": "a", "fmu": "A.fmu"}], "connections": ["a.y b.u"]}"#);
        assert!(m.contains("connection 'a.y b.u'"), "{m}");
        let m =
            e(r#"{"components": [{"name": "a", "fmu": "A.fmu"}], "connections": ["a -> b.u"]}"#);
        assert!(m.contains("'a': expected component.variable"), "{m}");
        let m =
            e(r#"{"components": [{"name": "a", "fmu": "A.fmu"}, {"name": "a", "fmu": "B.fmu"}]}"#);
        assert!(m.contains("'a' is named twice"), "{m}");
        let m = e(r#"{"components": [{"name": "a", "fmu": "A.fmu", "parameters": {"k": [1]}}]}"#);
        assert!(m.contains("parameter 'k' = [1]"), "{m}");
        let m = e(r#"{"componets": []}"#);
        assert!(m.contains("componets"), "{m}");
    }
}
