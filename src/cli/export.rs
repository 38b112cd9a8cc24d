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
    /// Write only an inverse FMU exported for this case (a built-in case or a case file):
    /// `<out>/NpsAuvInverse-<case name>.fmu`, whose start values, units and reference inputs
    /// are that case's; for a case that names a Model Exchange plant FMU,
    /// `<out>/<Plant>Inverse-<case name>.fmu` with the plant FMU in its resources.
    #[arg(long, value_name = "CASE")]
    case: Option<String>,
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
    lib: &std::path::Path,
    out: &std::path::Path,
) -> Result<std::path::PathBuf, Box<dyn std::error::Error>> {
    use invsim::fmi2::plant_table::{PLANT_FILE, described_for, packed_case_text};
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
    let file = format!(
        "{}-{}",
        d.info.model_name,
        invsim::package::inverse_file_name(&case.file.name).trim_start_matches("NpsAuvInverse-")
    );
    let p = invsim::package::build_fmu_as(d, lib, out, &file)?;
    println!(
        "{} ({} for case {}, plant {} packed in its resources, GUID {})",
        p.display(),
        d.info.model_name,
        case.file.name,
        source.display(),
        d.guid
    );
    Ok(p)
}

pub fn run(a: ExportArgs) -> Result<(), Box<dyn std::error::Error>> {
    let lib = match a.library {
        Some(l) => l,
        None => default_library()?,
    };
    let inverse_for =
        |case: &invsim::case::Case| -> Result<std::path::PathBuf, Box<dyn std::error::Error>> {
            let d = invsim::fmi2::inverse_table::described_for_case(case)?;
            let file = invsim::package::inverse_file_name(&case.file.name);
            let p = invsim::package::build_fmu_as(d, &lib, &a.out, &file)?;
            println!(
                "{} (NpsAuvInverse for case {}, GUID {})",
                p.display(),
                case.file.name,
                d.guid
            );
            Ok(p)
        };
    if let Some(name) = &a.case {
        let case = invsim::case::Case::load(name)?;
        if case.file.plant.is_some() {
            plant_inverse(&case, &lib, &a.out)?;
        } else {
            inverse_for(&case)?;
        }
        return Ok(());
    }
    for d in invsim::package::all() {
        let p = invsim::package::build_fmu(d, &lib, &a.out)?;
        println!("{} ({}, GUID {})", p.display(), d.info.model_name, d.guid);
    }
    inverse_for(&invsim::case::Case::load(
        invsim::package::VERIFICATION_CASE,
    )?)?;
    // The guidance example's inverse FMU (heading reference from outside) and its system file.
    inverse_for(&invsim::case::Case::load("paper-5.2a-guided")?)?;
    let guided =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/guidance/guided.json");
    if guided.exists() {
        let p = a.out.join("guided.json");
        std::fs::copy(&guided, &p)?;
        println!(
            "{} (needs ZigZag.fmu: pythonfmu build -f examples/guidance/zigzag.py)",
            p.display()
        );
    }
    // The verification system: an .ssp holding both FMUs, and the OSP description beside them.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/verification");
    let ssd = root.join("SystemStructure.ssd");
    if ssd.exists() {
        let p = invsim::package::build_ssp(&ssd, &a.out)?;
        println!("{}", p.display());
        let osp = a.out.join("OspSystemStructure.xml");
        std::fs::copy(root.join("OspSystemStructure.xml"), &osp)?;
        println!("{}", osp.display());
    }
    if a.trivial {
        let p = invsim::package::build_fmu(invsim::package::trivial(), &lib, &a.out)?;
        println!("{} (benchmark reference)", p.display());
    }
    if let Some(dir) = a.descriptions {
        for p in invsim::package::write_descriptions(&dir)? {
            println!("{}", p.display());
        }
    }
    Ok(())
}
