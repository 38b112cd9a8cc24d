//! Records where cargo puts this build's artefacts, so that an installed `invsim` (`cargo
//! install --path .` copies only the executable) still finds the FMU library libinvsim.so
//! built beside it in the same build: `invsim export` looks there after its own folder. And it
//! compiles the importer's C logger (src/import/logger.c).

fn main() {
    // OUT_DIR is <target dir>/<profile>/build/invsim-<hash>/out (with --target, <target
    // dir>/<triple>/<profile>/...): three levels up is the folder of the built library.
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR for build scripts");
    let dir = std::path::Path::new(&out)
        .ancestors()
        .nth(3)
        .map(|p| p.display().to_string())
        .unwrap_or_default();
    println!("cargo:rustc-env=INVSIM_BUILD_DIR={dir}");
    println!("cargo:rerun-if-changed=build.rs");
    // The importer's FMI 2.0 logger: C, because FMUs call it C-variadic (printf-like), which
    // Rust cannot define. Built for the target with its C compiler (cc finds the cross ones).
    println!("cargo:rerun-if-changed=src/import/logger.c");
    if std::env::var_os("CARGO_FEATURE_FMI").is_none() {
        return; // no importer in this build (the browser explorer's)
    }
    cc::Build::new()
        .file("src/import/logger.c")
        .warnings(true)
        .compile("invsim_import_logger");
}
