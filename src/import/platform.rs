//! Where an unpacked FMU keeps the binary for this host: the FMI 2.0 platform folders
//! (linux64, win64, darwin64; aarch64-linux on ARM Linux) and the FMI 3.0 platform tuples.

use std::path::Path;

/// The FMI 2.0 platform folders and library suffixes, the host's first: `binaries/win64`
/// (.dll), `darwin64` (.dylib), `linux64` (.so); on Linux ARM `aarch64-linux` (the FMI 3 name,
/// which invsim's FMUs carry) before `linux64` (where an FMU exported for that host puts it).
pub const HOST_PLATFORMS: &[(&str, &str)] = if cfg!(windows) {
    &[("win64", "dll")]
} else if cfg!(target_vendor = "apple") {
    &[("darwin64", "dylib")]
} else if cfg!(target_arch = "aarch64") {
    &[("aarch64-linux", "so"), ("linux64", "so")]
} else {
    &[("linux64", "so")]
};

/// The binary of model `id` for this host in the unpacked FMU at `dir` (the first platform
/// folder that has it; the first candidate when none does, for the error message).
pub fn platform_binary(dir: &Path, id: &str) -> std::path::PathBuf {
    let candidates: Vec<_> = HOST_PLATFORMS
        .iter()
        .map(|(p, ext)| dir.join("binaries").join(p).join(format!("{id}.{ext}")))
        .collect();
    candidates
        .iter()
        .find(|p| p.exists())
        .unwrap_or(&candidates[0])
        .clone()
}

/// The FMI 3.0 platform tuple of this host and its library suffix.
pub const HOST_PLATFORM3: (&str, &str) = if cfg!(windows) {
    ("x86_64-windows", "dll")
} else if cfg!(target_vendor = "apple") {
    if cfg!(target_arch = "aarch64") {
        ("aarch64-darwin", "dylib")
    } else {
        ("x86_64-darwin", "dylib")
    }
} else if cfg!(target_arch = "aarch64") {
    ("aarch64-linux", "so")
} else {
    ("x86_64-linux", "so")
};

/// The binary of model `id` for this host in an unpacked FMI 3.0 FMU.
pub fn platform_binary3(dir: &Path, id: &str) -> std::path::PathBuf {
    let (p, ext) = HOST_PLATFORM3;
    dir.join("binaries").join(p).join(format!("{id}.{ext}"))
}
