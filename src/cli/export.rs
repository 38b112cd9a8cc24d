//! `invsim export`: build NpsAuv.fmu and NpsAuvInverse.fmu, or an inverse FMU for one case.

use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct ExportArgs {
    /// Folder for the .fmu files.
    #[arg(long, value_name = "DIR", default_value = "fmu")]
    out: PathBuf,
    /// The shared library to package (default: libinvsim.so beside this executable, as cargo
    /// builds it, else in the folder where the build of this executable left it: an invsim
    /// installed by `cargo install --path .` finds the one in the source's target/release).
    #[arg(long, value_name = "LIB.so")]
    library: Option<PathBuf>,
    /// Also write the model descriptions into this folder (the committed copies live in
    /// modelDescription/).
    #[arg(long, value_name = "DIR")]
    descriptions: Option<PathBuf>,
    /// Also build Trivial.fmu, the benchmark reference (a master's own cost per step).
    #[arg(long)]
    trivial: bool,
    /// The folder of the other platforms' libraries, one subfolder per FMI platform (win64,
    /// aarch64-linux, darwin64, linux64), as scripts/cross-build leaves them (default:
    /// target/platforms/<profile> beside the library).
    #[arg(long, value_name = "DIR")]
    platforms: Option<PathBuf>,
    /// Pack only this host's library (binaries/linux64): smaller FMUs, for local use.
    #[arg(long, conflicts_with_all = ["platforms", "platform"])]
    host_only: bool,
    /// Export for one host instead: `aarch64-linux` packs the ARM Linux library as
    /// binaries/linux64 alone (fmpy's FMI 2 loader on ARM Linux looks there only).
    #[arg(long, value_name = "PLATFORM")]
    platform: Option<String>,
    /// Write only an inverse FMU exported for this case (a built-in case or a case file):
    /// `<out>/NpsAuvInverse-<case name>.fmu`, whose start values, units and reference inputs
    /// are that case's; for a case that names a Model Exchange plant FMU,
    /// `<out>/<Plant>Inverse-<case name>.fmu` with the plant FMU in its resources.
    #[arg(long, value_name = "CASE")]
    case: Option<String>,
    /// The FMI version of the FMUs: 2 (FMI 2.0) or 3 (FMI 3.0: the same variables and value
    /// references, plus the `states` and `actuators` arrays, intermediate update and early
    /// return; binaries under the FMI 3 platform tuples). The same library serves both.
    #[arg(long, value_name = "VERSION", default_value = "2", value_parser = ["2", "3"])]
    fmi: String,
    /// With --fmi 3: leave the `states` and `actuators` arrays out of the description (each
    /// value keeps its scalar variable), for masters that cannot read FMI 3 arrays (rust-fmi's
    /// fmi-sim 0.7 asks for one value per array and is refused).
    #[arg(long)]
    no_arrays: bool,
}

/// libinvsim.so beside the executable, else where this executable's build put it.
fn default_library() -> Result<PathBuf, Box<dyn std::error::Error>> {
    let exe = std::env::current_exe()?;
    let dir = exe.parent().ok_or("cannot find the executable's folder")?;
    let candidates = [
        dir.join("libinvsim.so"),
        PathBuf::from(env!("INVSIM_BUILD_DIR")).join("libinvsim.so"),
    ];
    if let Some(found) = candidates.iter().find(|p| p.is_file()) {
        return Ok(found.clone());
    }
    Err(format!(
        "the FMU library libinvsim.so is neither beside this executable ({}) nor where its build \
         put it ({}): build it in the source folder with `cargo build --release --lib`, or pass \
         --library PATH",
        candidates[0].display(),
        candidates[1].display()
    )
    .into())
}

/// The inverse FMU of a plant case: the case (its plant path rewritten) and the plant FMU in a
/// staging folder laid out as the FMU's resources, the description built from them as the
/// binary will build it at instantiation, then the archive.
fn plant_inverse(
    case: &invsim::case::Case,
    fmi: invsim::package::Fmi,
    libs: &[(String, PathBuf)],
    out: &std::path::Path,
) -> Result<std::path::PathBuf, Box<dyn std::error::Error>> {
    use invsim::export::plant_table::{PLANT_FILE, described_for, packed_case_text};
    let spec = case.file.plant.as_ref().ok_or("the case names no plant")?;
    let source = case.dir.join(&spec.fmu);
    if spec.kind.as_deref() == Some("co-simulation") {
        return Err(format!(
            "case {}: inverse FMUs of co-simulation plants are not exported (the exported FMU \
             runs the plant through Model Exchange); `invsim inverse` runs the case",
            case.file.name
        )
        .into());
    }
    let staging = invsim::import::archive::TempDir::new("invsim-export")?;
    std::fs::copy(&source, staging.path.as_path().join(PLANT_FILE))
        .map_err(|e| format!("{}: {e}", source.display()))?;
    let text = packed_case_text(case);
    std::fs::write(staging.path.as_path().join("case.json"), &text)?;
    let d = described_for(&text, staging.path.as_path())?;
    let file = invsim::package::inverse_file_name(d.info.model_name, &case.file.name);
    let p = invsim::package::build_fmu_version(d, fmi, libs, out, &file)?;
    println!(
        "{} ({} for case {}, plant {} packed in its resources, {} {})",
        p.display(),
        d.info.model_name,
        case.file.name,
        source.display(),
        token_word(fmi),
        d.guid
    );
    Ok(p)
}

/// The FMI platforms an FMU can carry, their library's file name from cargo, and what builds it.
const PLATFORMS: [(&str, &str, &str); 4] = [
    (
        "linux64",
        "libinvsim.so",
        "glibc 2.28 baseline: cargo-zigbuild and zig",
    ),
    ("win64", "invsim.dll", "x86_64-w64-mingw32-gcc"),
    ("aarch64-linux", "libinvsim.so", "aarch64-linux-gnu-gcc"),
    (
        "darwin64",
        "libinvsim.dylib",
        "cargo-zigbuild, zig and llvm-lipo",
    ),
];

/// The binaries to pack, by FMI platform folder: the host's library as linux64 unless a
/// cross-built one is there and current, and every other platform found in `dir`; a platform
/// missing or older than the host library is reported and left out.
fn platform_libraries(
    host: &std::path::Path,
    dir: &std::path::Path,
    only: Option<&str>,
) -> Result<Vec<(String, PathBuf)>, Box<dyn std::error::Error>> {
    let built = |p: &std::path::Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let host_time = built(host);
    // Each other platform's binary, or why it is left out: not built, or older than this build.
    let stale = std::cell::RefCell::new(Vec::new());
    let find = |platform: &str, file: &str| {
        let p = dir.join(platform).join(file);
        match (built(&p), host_time) {
            (Some(t), Some(h)) if t >= h => Some(p),
            (Some(_), _) => {
                stale.borrow_mut().push(platform.to_string());
                None
            }
            (None, _) => None,
        }
    };
    if let Some(platform) = only {
        if platform != "aarch64-linux" {
            return Err(format!("--platform {platform}: expected aarch64-linux").into());
        }
        let p = find("aarch64-linux", "libinvsim.so").ok_or_else(|| {
            format!(
                "--platform aarch64-linux: no current {} (build it with `scripts/cross-build \
                 aarch64-linux`)",
                dir.join("aarch64-linux/libinvsim.so").display()
            )
        })?;
        return Ok(vec![("linux64".into(), p)]);
    }
    let mut libs = Vec::new();
    let mut missing = Vec::new();
    for (platform, file, needs) in PLATFORMS {
        match (platform, find(platform, file)) {
            ("linux64", found) => libs.push((
                "linux64".to_string(),
                found.unwrap_or_else(|| host.to_path_buf()),
            )),
            (_, Some(p)) => libs.push((platform.to_string(), p)),
            (_, None) => missing.push((platform, needs)),
        }
    }
    if !missing.is_empty() {
        // Not an error: the FMUs run on this host; the note says how to add the others.
        let stale = stale.borrow();
        let why: Vec<String> = missing
            .iter()
            .map(|(p, needs)| {
                if stale.iter().any(|s| s == p) {
                    format!("{p} (its binary is older than this build)")
                } else {
                    format!("{p} (needs {needs})")
                }
            })
            .collect();
        eprintln!(
            "note: the FMUs carry {} only; `scripts/cross-build` adds {} (into {})",
            libs.iter()
                .map(|l| l.0.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            why.join(", "),
            dir.display()
        );
    }
    Ok(libs)
}

/// What the version calls the description's identity: FMI 3's instantiationToken, FMI 2's GUID.
fn token_word(fmi: invsim::package::Fmi) -> &'static str {
    if fmi != invsim::package::Fmi::V2 {
        "instantiationToken"
    } else {
        "GUID"
    }
}

pub fn run(a: ExportArgs) -> Result<(), Box<dyn std::error::Error>> {
    if a.no_arrays && a.fmi != "3" {
        return Err("--no-arrays needs --fmi 3: FMI 2.0 descriptions have no arrays".into());
    }
    let fmi = if a.fmi == "3" && a.no_arrays {
        invsim::package::Fmi::V3Scalars
    } else if a.fmi == "3" {
        invsim::package::Fmi::V3
    } else {
        invsim::package::Fmi::V2
    };
    let lib = match &a.library {
        Some(l) => l.clone(),
        None => default_library()?,
    };
    let dir = a.platforms.clone().unwrap_or_else(|| {
        let folder = lib.parent().unwrap_or(std::path::Path::new("."));
        let profile = folder.file_name().unwrap_or_default();
        folder
            .parent()
            .unwrap_or(std::path::Path::new("."))
            .join("platforms")
            .join(profile)
    });
    let libs = if a.host_only {
        vec![("linux64".to_string(), lib.clone())]
    } else {
        platform_libraries(&lib, &dir, a.platform.as_deref())?
    };
    println!(
        "platforms: {}",
        libs.iter()
            .map(|(p, l)| format!("{p} ({})", l.display()))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let inverse_for =
        |case: &invsim::case::Case| -> Result<std::path::PathBuf, Box<dyn std::error::Error>> {
            let d = invsim::export::inverse_table::described_for_case(case)?;
            let file = invsim::package::inverse_file_name(d.info.model_name, &case.file.name);
            let p = invsim::package::build_fmu_version(d, fmi, &libs, &a.out, &file)?;
            println!(
                "{} ({} FMI {} for case {}, {} {})",
                p.display(),
                d.info.model_name,
                a.fmi,
                case.file.name,
                token_word(fmi),
                d.guid
            );
            Ok(p)
        };
    if let Some(name) = &a.case {
        let case = invsim::case::Case::load(name)?;
        if case.file.plant.is_some() {
            plant_inverse(&case, fmi, &libs, &a.out)?;
        } else {
            inverse_for(&case)?;
        }
        return Ok(());
    }
    for d in invsim::package::all() {
        let p = invsim::package::build_fmu_version(d, fmi, &libs, &a.out, d.info.model_identifier)?;
        println!(
            "{} ({} FMI {}, {} {})",
            p.display(),
            d.info.model_name,
            a.fmi,
            token_word(fmi),
            d.guid
        );
    }
    inverse_for(&invsim::case::Case::load(
        invsim::package::VERIFICATION_CASE,
    )?)?;
    // The guidance example's inverse FMU (heading reference from outside) and its system file.
    inverse_for(&invsim::case::Case::load("paper-5.2a-guided")?)?;
    let guided =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/guidance/guided.json");
    // The system files name FMI 2 FMUs.
    if fmi == invsim::package::Fmi::V2 && guided.exists() {
        let p = a.out.join("guided.json");
        std::fs::copy(&guided, &p)?;
        println!(
            "{} (needs ZigZag.fmu: pythonfmu build -f examples/guidance/zigzag.py examples/guidance/zigzag_reference.py)",
            p.display()
        );
    }
    // The verification system: an .ssp holding both FMUs, and the OSP description beside them.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/verification");
    let ssd = root.join("SystemStructure.ssd");
    if fmi == invsim::package::Fmi::V2 && ssd.exists() {
        let p = invsim::package::build_ssp(&ssd, &a.out)?;
        println!("{}", p.display());
        let osp = a.out.join("OspSystemStructure.xml");
        std::fs::copy(root.join("OspSystemStructure.xml"), &osp)?;
        println!("{}", osp.display());
    }
    if a.trivial {
        let t = invsim::package::trivial();
        let p = invsim::package::build_fmu_version(t, fmi, &libs, &a.out, t.info.model_identifier)?;
        println!("{} (benchmark reference)", p.display());
    }
    if let Some(dir) = a.descriptions {
        for p in invsim::package::write_descriptions(&dir)? {
            println!("{}", p.display());
        }
    }
    Ok(())
}
