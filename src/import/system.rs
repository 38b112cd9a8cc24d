//! Co-simulation systems read from SSP (an .ssp archive or a SystemStructure.ssd: components,
//! connections, parameter bindings, default experiment) or from libcosim's
//! OspSystemStructure.xml. Elements are matched by local name, whatever their namespace prefix.

use super::archive::{MAX_UNPACKED, TempDir, unpack};
use crate::error::ImportError;
use quick_xml::events::{BytesStart, Event};
use std::path::{Path, PathBuf};

/// One component: a name, its FMU and its parameter values (name, value text).
#[derive(Clone, Debug, PartialEq)]
pub struct ComponentSpec {
    pub name: String,
    pub source: PathBuf,
    pub parameters: Vec<(String, String)>,
}

/// A connection from an output to an input: (component, variable) pairs.
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub from: (String, String),
    pub to: (String, String),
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

    /// Read a system from an .ssp, a .ssd or an OspSystemStructure.xml.
    pub fn load(path: &Path) -> Result<System, ImportError> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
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
                            sys.connections.push(Connection { from, to });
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
