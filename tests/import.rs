//! The importer on broken and malicious archives (built on the fly), and instances freed and
//! libraries unloaded on every path.

use invsim::error::ImportError;
use invsim::import::Fmu;
use invsim::import::instance::LIVE_INSTANCES;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::Ordering;
use zip::write::SimpleFileOptions;

static SERIAL: Mutex<()> = Mutex::new(());

#[path = "common/scratch.rs"]
mod scratch_dir;

fn scratch(name: &str) -> scratch_dir::Scratch {
    scratch_dir::Scratch::new("import", name)
}

enum Entry<'a> {
    File(&'a str, &'a [u8]),
    Link(&'a str, &'a str),
}

fn archive(dir: &Path, entries: &[Entry]) -> PathBuf {
    let p = dir.join("test.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&p).unwrap());
    let o = SimpleFileOptions::default();
    for e in entries {
        match e {
            Entry::File(n, b) => {
                z.start_file(*n, o).unwrap();
                z.write_all(b).unwrap();
            }
            Entry::Link(n, t) => z.add_symlink(*n, *t, o).unwrap(),
        }
    }
    z.finish().unwrap();
    p
}

fn message(r: Result<Fmu, ImportError>) -> String {
    match r {
        Ok(_) => panic!("the archive was accepted"),
        Err(e) => e.to_string(),
    }
}

const MD: &str = r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}">
<CoSimulation modelIdentifier="M"/><ModelVariables>
<ScalarVariable name="y" valueReference="0" causality="output"><Real/></ScalarVariable></ModelVariables>
<ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure></fmiModelDescription>"#;

#[test]
fn malicious_and_broken_archives_are_refused_clearly() {
    let _g = SERIAL.lock().unwrap();
    let d = scratch("bad");
    // Named after this process: parallel runs of the suite never share the file.
    let evil = format!("invsim-evil-{}.txt", std::process::id());
    let outside = std::env::temp_dir().join(&evil);
    let _ = std::fs::remove_file(&outside);
    let slip = format!("../../{evil}");
    let absolute = format!("/tmp/{evil}");
    let v1 = MD.replace("2.0\"", "1.0\"");
    let cases: Vec<(Vec<Entry>, &str)> = vec![
        (vec![Entry::File(&slip, b"x")], "zip-slip"),
        (vec![Entry::File(&absolute, b"x")], "absolute path"),
        (
            vec![Entry::Link("binaries/linux64/M.so", "/etc/passwd")],
            "symbolic link",
        ),
        (
            vec![Entry::File("resources/readme.txt", b"x")],
            "no modelDescription.xml",
        ),
        (
            vec![Entry::File("modelDescription.xml", b"<fmiModelDescription")],
            "not a valid FMI 2.0",
        ),
        (
            vec![Entry::File("modelDescription.xml", v1.as_bytes())],
            "fmiVersion=\"1.0\"",
        ),
        (
            vec![Entry::File("modelDescription.xml", MD.as_bytes())],
            "no binary",
        ),
    ];
    for (entries, expect) in cases {
        let p = archive(&d, &entries);
        let m = message(Fmu::open(&p));
        assert!(m.contains(expect), "expected '{expect}' in: {m}");
    }
    assert!(
        !outside.exists(),
        "nothing is written outside the temporary folder"
    );
    // No binary for this host: the .fmu is named, with what was expected and what it has.
    let p = archive(
        &d,
        &[
            Entry::File("modelDescription.xml", MD.as_bytes()),
            Entry::File("binaries/win64/M.dll", b"MZ"),
        ],
    );
    let m = message(Fmu::open(&p));
    let platform = invsim::import::platform::HOST_PLATFORMS[0];
    assert!(
        m.starts_with(&p.display().to_string())
            && m.contains(&format!(
                "expected binaries/{}/M.{}",
                platform.0, platform.1
            ))
            && m.contains("it has binaries for win64"),
        "{m}"
    );
    // Oversized: a limit of 1000 bytes and an entry of 5000.
    let big = vec![b'a'; 5000];
    let p = archive(
        &d,
        &[
            Entry::File("modelDescription.xml", MD.as_bytes()),
            Entry::File("resources/big", &big),
        ],
    );
    let m = message(Fmu::open_with_limit(&p, 1000));
    assert!(m.contains("zip bomb"), "{m}");
    // A binary that lacks the FMI functions.
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
    ]
    .iter()
    .map(Path::new)
    .find(|p| p.exists())
    .expect("libm");
    let lib = std::fs::read(libm).unwrap();
    let p = archive(
        &d,
        &[
            Entry::File("modelDescription.xml", MD.as_bytes()),
            Entry::File("binaries/linux64/M.so", &lib),
        ],
    );
    let m = message(Fmu::open(&p));
    assert!(m.contains("does not export fmi2GetTypesPlatform"), "{m}");
    // Not a zip at all.
    std::fs::write(d.join("junk.fmu"), b"hello").unwrap();
    assert!(message(Fmu::open(&d.join("junk.fmu"))).contains("not a zip archive"));
}

fn own_fmu(dir: &Path) -> PathBuf {
    // The cdylib is not rebuilt by `cargo test`: build it, then package the inverse FMU.
    let status = std::process::Command::new(env!("CARGO"))
        .args(["build", "--lib", "--quiet"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .status()
        .unwrap();
    assert!(status.success());
    let target = std::env::var("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    let lib = target.join("debug").join("libinvsim.so");
    let d = invsim::package::all()[1];
    invsim::package::build_fmu(d, &lib, dir).unwrap()
}

#[path = "common/rss.rs"]
mod rss;
use rss::rss_kib;

#[test]
fn instances_are_freed_and_the_library_unloaded_on_every_path() {
    let _g = SERIAL.lock().unwrap();
    let d = scratch("leak");
    let path = own_fmu(&d);
    let fmu = Fmu::open(&path).unwrap();
    let dir = fmu.dir().to_path_buf();
    assert_eq!(LIVE_INSTANCES.load(Ordering::SeqCst), 0);
    // Error paths: a failed step and a refused call still free the instance.
    {
        let mut i = fmu.instantiate("a", false, false).unwrap();
        assert!(i.do_step(0.0, 0.1).is_err(), "DoStep before initialisation");
        let e = i.do_step(0.0, 0.1).unwrap_err().to_string();
        assert!(
            e.contains("fmi2DoStep") && e.contains("illegal call sequence"),
            "{e}"
        );
        assert_eq!(LIVE_INSTANCES.load(Ordering::SeqCst), 1);
    }
    assert_eq!(LIVE_INSTANCES.load(Ordering::SeqCst), 0);
    for _ in 0..100 {
        drop(fmu.instantiate("warm", false, false).unwrap());
    }
    let before = rss_kib();
    for k in 0..1000 {
        let mut i = fmu.instantiate(&format!("i{k}"), false, false).unwrap();
        if k % 100 == 0 {
            i.setup_experiment(0.0, None).unwrap();
            i.enter_initialization_mode().unwrap();
            i.exit_initialization_mode().unwrap();
            i.do_step(0.0, 0.1).unwrap();
        }
    }
    let growth = rss_kib().saturating_sub(before);
    assert_eq!(LIVE_INSTANCES.load(Ordering::SeqCst), 0);
    assert!(
        growth < 2048,
        "memory grew by {growth} KiB over 1000 instantiate/free cycles"
    );
    let maps = std::fs::read_to_string("/proc/self/maps").unwrap();
    assert!(
        maps.contains(dir.to_str().unwrap()),
        "loaded while the Fmu lives"
    );
    drop(fmu);
    let maps = std::fs::read_to_string("/proc/self/maps").unwrap();
    assert!(
        !maps.contains(dir.to_str().unwrap()),
        "the library is unloaded with the last user"
    );
    assert!(!dir.exists(), "the unpacked folder is removed");
}

#[test]
fn loading_and_unloading_the_library_loses_no_memory() {
    // A master that loads the FMU's binary for every run (fmpy's simulate_fmu does) must not
    // lose the model descriptions each time: they are freed when the library is unloaded.
    let _g = SERIAL.lock().unwrap();
    let d = scratch("reload");
    let path = own_fmu(&d);
    let fmu = Fmu::open(&path).unwrap();
    let lib = d.join("reload.so");
    std::fs::copy(
        fmu.dir().join("binaries/linux64").join(format!(
            "{}.so",
            fmu.md.co_simulation().unwrap().model_identifier
        )),
        &lib,
    )
    .unwrap();
    let guid = std::ffi::CString::new(fmu.md.guid.clone()).unwrap();
    // Nothing else may hold the library, or it is never unloaded.
    drop(fmu);
    let cycle = || {
        let api = invsim::import::library::Api::load(&lib).unwrap();
        let name = c"reload";
        // SAFETY: the FMI functions of a loaded library, called in a legal sequence.
        unsafe {
            let c = (api.instantiate)(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            );
            assert!(!c.is_null());
            (api.free_instance)(c);
        }
    };
    for _ in 0..10 {
        cycle();
    }
    let before = rss_kib();
    for _ in 0..100 {
        cycle();
    }
    let growth = rss_kib().saturating_sub(before);
    assert!(
        growth < 2048,
        "memory grew by {growth} KiB over 100 load/instantiate/free/unload cycles"
    );
}

/// A Real variable without a unit of its own takes its declared type's unit and display unit
/// (FMI 2 SimpleType, FMI 3 Float64Type): the Reference FMUs declare every unit that way, and
/// so do invsim's own FMI 3 descriptions.
#[test]
fn units_come_through_declared_types_in_both_fmi_versions() {
    use invsim::import::description::ModelDescription;
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference_fmus");
    for version in ["fmi2", "fmi3"] {
        let fmu = Fmu::open(Path::new(&format!("{dir}/{version}/BouncingBall.fmu"))).unwrap();
        let v = fmu.md.variables.iter().find(|v| v.name == "v").unwrap();
        assert_eq!(v.unit.as_deref(), Some("m/s"), "{version} BouncingBall v");
    }
    let ours = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/fmi3/NpsAuv.xml"
    ))
    .unwrap();
    assert!(
        !ours.contains(" unit=\"m/s\" start"),
        "units on the variables"
    );
    let md = ModelDescription::parse(&ours).unwrap();
    let theta = md.variables.iter().find(|v| v.name == "theta").unwrap();
    assert_eq!(theta.unit.as_deref(), Some("rad"));
    assert_eq!(theta.display_unit.as_deref(), Some("deg"));
    let n = md.variables.iter().find(|v| v.name == "n").unwrap();
    assert_eq!(n.display_unit.as_deref(), Some("rpm"));
}

/// The two readers build one description: the Reference FMUs that exist in both versions read
/// alike, variable for variable (FMI 3's value references aside), in states, outputs and their
/// dependencies, units and capabilities.
#[test]
fn the_fmi2_and_fmi3_readers_agree_on_the_reference_fmus() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference_fmus");
    for name in ["BouncingBall", "Dahlquist", "VanDerPol", "Stair"] {
        let open = |v: &str| Fmu::open(Path::new(&format!("{dir}/{v}/{name}.fmu"))).unwrap();
        let (two, three) = (open("fmi2"), open("fmi3"));
        let (a, b) = (&two.md, &three.md);
        assert_eq!(a.fmi_version, "2.0");
        assert_eq!(
            b.fmi_version, "3.0",
            "{name}: the version is the description's"
        );
        // The kinds and words must agree (Feedthrough is left out: its FMI 3 version has types
        // FMI 2 lacks).
        let words = |md: &invsim::import::ModelDescription| -> Vec<String> {
            md.variables
                .iter()
                .filter(|v| v.kind != invsim::import::description::Kind::Binary)
                .map(|v| {
                    format!(
                        "{} {:?} {} {} {:?} {:?} {:?} deriv {:?}",
                        v.name,
                        v.kind,
                        v.causality,
                        v.variability,
                        v.initial,
                        v.unit,
                        v.start,
                        v.derivative.map(|k| &md.variables[k].name),
                    )
                })
                .collect()
        };
        let (wa, wb) = (words(a), words(b));
        let missing: Vec<&String> = wa.iter().filter(|w| !wb.contains(w)).collect();
        assert!(
            missing.is_empty(),
            "{name}: FMI 3 reads these otherwise: {missing:#?}\nFMI 3 {wb:#?}"
        );
        assert_eq!(
            a.states().len(),
            b.states().len(),
            "{name}: the same continuous states"
        );
        let outputs = |md: &invsim::import::ModelDescription| -> Vec<String> {
            md.outputs
                .iter()
                .map(|o| {
                    let deps = o.dependencies.as_ref().map(|d| {
                        d.iter()
                            .map(|&k| md.variables[k].name.clone())
                            .collect::<Vec<_>>()
                    });
                    format!("{} <- {deps:?}", md.variables[o.index].name)
                })
                .collect()
        };
        assert_eq!(outputs(a), outputs(b), "{name}: the same outputs");
        assert_eq!(a.default, b.default, "{name}: the same default experiment");
        assert_eq!(
            a.me.as_ref().map(|m| &m.model_identifier),
            b.me.as_ref().map(|m| &m.model_identifier)
        );
    }
}

/// What the FMI 2 reader says of a broken description: each message names the element and the
/// bad value.
#[test]
fn a_broken_fmi2_description_is_refused_by_name() {
    use invsim::import::ModelDescription;
    let md = |var: &str, structure: &str| {
        format!(
            r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0" modelName="M" guid="{{1}}">
<CoSimulation modelIdentifier="M"/>
<UnitDefinitions><Unit name="m"/></UnitDefinitions>
<TypeDefinitions><SimpleType name="Mode"><Enumeration><Item name="a" value="1"/></Enumeration></SimpleType></TypeDefinitions>
<ModelVariables>
<ScalarVariable name="x" valueReference="1" causality="output"><Real unit="m"/></ScalarVariable>
{var}
</ModelVariables>
<ModelStructure>{structure}</ModelStructure></fmiModelDescription>"#
        )
    };
    let sv = |attrs: &str, ty: &str| {
        format!(r#"<ScalarVariable name="y" valueReference="2" {attrs}>{ty}</ScalarVariable>"#)
    };
    let cases = [
        (
            sv(r#"causality="outptu""#, "<Real/>"),
            "",
            "ScalarVariable 'y': unknown causality 'outptu'",
        ),
        (
            sv(r#"variability="sometimes""#, "<Real/>"),
            "",
            "unknown variability 'sometimes': expected constant",
        ),
        (
            sv(r#"initial="maybe""#, "<Real/>"),
            "",
            "ScalarVariable 'y': unknown initial 'maybe'",
        ),
        (
            sv(r#"causality="structuralParameter""#, "<Integer/>"),
            "",
            "(an FMI 3.0 word)",
        ),
        (
            sv(r#"causality="input""#, "<Real/>"),
            "",
            "ScalarVariable 'y': an input needs a start value",
        ),
        (
            sv("", r#"<Real unit="km"/>"#),
            "",
            "ScalarVariable 'y': unit 'km' is not in UnitDefinitions",
        ),
        (
            sv("", r#"<Real min="low"/>"#),
            "",
            r#"ScalarVariable 'y': min="low" is not a number"#,
        ),
        (
            sv("", "<Enumeration/>"),
            "",
            "ScalarVariable 'y': Enumeration without declaredType",
        ),
        (
            sv("", r#"<Enumeration declaredType="Gear"/>"#),
            "",
            "declaredType 'Gear' is not defined",
        ),
        (
            sv("", "<Real/><Integer/>"),
            "",
            "needs exactly one of Real, Integer",
        ),
        (
            sv("", r#"<Real derivative="2"/>"#),
            "",
            r#"ScalarVariable 'y': derivative="2" is not the index of another Real variable 1..2"#,
        ),
        (
            r#"<ScalarVariable name="x" valueReference="2"><Real/></ScalarVariable>"#.into(),
            "",
            "ScalarVariable 'x': the name is used twice",
        ),
        (
            String::new(),
            r#"<Outputs><Unknown index="3"/></Outputs>"#,
            "ModelStructure/Outputs: Unknown index 3 out of range 1..1",
        ),
        (
            String::new(),
            r#"<Outputs><Unknown index="1" dependencies="1 z"/></Outputs>"#,
            "dependency 'z' is not an index 1..1",
        ),
        (
            String::new(),
            r#"<Outputs><Unknown index="1" dependencies="7"/></Outputs>"#,
            "dependency '7' is not an index 1..1",
        ),
        (
            String::new(),
            r#"<InitialUnknowns><Unknown index="0"/></InitialUnknowns>"#,
            "ModelStructure/InitialUnknowns: Unknown index 0 out of range",
        ),
    ];
    for (var, structure, expect) in cases {
        let e = ModelDescription::parse(&md(&var, structure))
            .unwrap_err()
            .to_string();
        assert!(e.contains(expect), "expected '{expect}' in: {e}");
    }
    // The same description unbroken reads, its output's dependency an index.
    let ok = ModelDescription::parse(&md(
        "",
        r#"<Outputs><Unknown index="1" dependencies=""/></Outputs>"#,
    ))
    .unwrap();
    assert_eq!(ok.outputs[0].dependencies, Some(vec![]));
    let e = ModelDescription::parse(
        &md("", "").replace("modelIdentifier=\"M\"", "modelIdentifier=\"../M\""),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("CoSimulation modelIdentifier=\"../M\" is not a plain file name"),
        "{e}"
    ); // The tolerance an error-controlled solver starts from, and the tool that wrote the FMU.
    let with = md("", "")
        .replace(
            "<ModelVariables>",
            r#"<DefaultExperiment stopTime="2" tolerance="1e-5"/><ModelVariables>"#,
        )
        .replace(
            r#"guid="{1}""#,
            r#"guid="{1}" generationTool="Dymola 2024x""#,
        );
    let d = ModelDescription::parse(&with).unwrap();
    assert_eq!(
        (d.default.stop, d.default.tolerance),
        (Some(2.0), Some(1e-5))
    );
    assert_eq!(d.generation_tool, "Dymola 2024x");
    assert!(!d.is_invsim());
}
