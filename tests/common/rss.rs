//! The test process's resident memory, for the memory-growth checks.

/// Resident set size in KiB, from VmRSS in /proc/self/status (the kernel gives it in kB, so no
/// page size is assumed).
pub fn rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap();
    let line = s
        .lines()
        .find(|l| l.starts_with("VmRSS:"))
        .expect("VmRSS in /proc/self/status");
    line.split_whitespace().nth(1).unwrap().parse().unwrap()
}
