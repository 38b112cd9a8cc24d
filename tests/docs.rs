//! The README and docs/ stand on their own: every relative link resolves to a file of the
//! repository (and its #anchor to a heading there), nothing points outside it, the pages the
//! README promises exist, and the README stays an entry page (at most 3,000 words, the paper and
//! the test command in its first 60 lines, a link to every guide page).

use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn pages() -> Vec<PathBuf> {
    let mut v = vec![Path::new(ROOT).join("README.md")];
    v.extend(md_files("docs"));
    v.extend(md_files("docs/guide"));
    v.sort();
    v
}

/// The .md files of a folder of the repository.
fn md_files(dir: &str) -> Vec<PathBuf> {
    std::fs::read_dir(Path::new(ROOT).join(dir))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect()
}

/// The anchors of a Markdown page's headings, as GitHub makes them (lower case, spaces to
/// hyphens, other punctuation dropped), outside code blocks.
fn anchors(text: &str) -> Vec<String> {
    let mut fence = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.starts_with("```") {
            fence = !fence;
        }
        if fence || !line.starts_with('#') {
            continue;
        }
        let title = line.trim_start_matches('#').trim();
        out.push(
            title
                .to_lowercase()
                .chars()
                .filter(|c| c.is_alphanumeric() || *c == ' ' || *c == '-' || *c == '_')
                .map(|c| if c == ' ' { '-' } else { c })
                .collect(),
        );
    }
    out
}

/// The targets of the Markdown links `[text](target)` in `text`.
fn links(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("](") {
        rest = &rest[i + 2..];
        if let Some(j) = rest.find(')') {
            out.push(rest[..j].to_string());
            rest = &rest[j..];
        }
    }
    out
}

#[test]
fn every_link_resolves_inside_the_repository() {
    let root = Path::new(ROOT).canonicalize().unwrap();
    let mut checked = 0;
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for target in links(&text) {
            if target.starts_with("http://") || target.starts_with("https://") {
                continue;
            }
            let file = target.split('#').next().unwrap();
            if file.is_empty() {
                continue;
            }
            let path = page.parent().unwrap().join(file);
            let resolved = path
                .canonicalize()
                .unwrap_or_else(|_| panic!("{}: link {target} leads nowhere", page.display()));
            if let Some((_, anchor)) = target.split_once('#')
                && file.ends_with(".md")
            {
                let there = anchors(&std::fs::read_to_string(&resolved).unwrap());
                assert!(
                    there.iter().any(|a| a == anchor),
                    "{}: link {target}: no heading '#{anchor}' there (its anchors: {there:?})",
                    page.display()
                );
            }
            assert!(
                resolved.starts_with(&root),
                "{}: link {target} leads outside the repository",
                page.display()
            );
            checked += 1;
        }
    }
    assert!(checked >= 5, "only {checked} links found");
}

#[test]
fn no_page_refers_to_files_a_user_does_not_have() {
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for bad in ["../shared", "shared/docs", "mission.md", "fmi2.md"] {
            assert!(
                !text.contains(bad),
                "{} mentions {bad}, which is not in the repository",
                page.display()
            );
        }
    }
}

#[test]
fn the_readme_points_to_the_model_the_method_and_the_fmu_variables() {
    let readme = std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap();
    for page in [
        "docs/model.md",
        "docs/method.md",
        "docs/fmus.md",
        "docs/architecture.md",
    ] {
        assert!(
            readme.contains(&format!("]({page})")),
            "README does not link {page}"
        );
        assert!(Path::new(ROOT).join(page).is_file(), "{page} is missing");
    }
}

#[test]
fn the_readme_is_an_entry_page() {
    let readme = std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap();
    let words = readme.split_whitespace().count();
    assert!(
        words <= 3000,
        "README.md has {words} words; at most 3,000 (the rest goes to docs/guide/)"
    );
    let head: String = readme.lines().take(60).collect::<Vec<_>>().join("\n");
    for must in [
        "Murray-Smith",
        "Inverse Simulation and Analysis of Underwater Vehicle Dynamics Using",
        "Mathematical and Computer Modelling of Dynamical Systems",
        "scripts/test",
        "scripts/demo",
    ] {
        assert!(head.contains(must), "README's first 60 lines lack '{must}'");
    }
    for page in md_files("docs/guide") {
        let name = page.file_name().unwrap().to_str().unwrap();
        assert!(
            readme.contains(&format!("](docs/guide/{name}")),
            "README does not link docs/guide/{name}"
        );
    }
}

#[test]
fn every_sample_session_prints_what_the_command_prints() {
    // A code block line `$ invsim ARGS` and the lines after it, up to the block's end, are the
    // command's output as a page shows it: they must be what invsim prints now.
    let mut checked = 0;
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            let Some(args) = line.strip_prefix("$ invsim ") else {
                continue;
            };
            let shown: Vec<&str> = lines[i + 1..]
                .iter()
                .take_while(|l| !l.starts_with("```") && !l.starts_with("$ "))
                .copied()
                .collect();
            let out = std::process::Command::new(env!("CARGO_BIN_EXE_invsim"))
                .args(args.split_whitespace())
                .current_dir(ROOT)
                .output()
                .unwrap();
            let printed = String::from_utf8_lossy(&out.stdout);
            let printed: Vec<&str> = printed.lines().collect();
            assert_eq!(
                printed,
                shown,
                "{}: the sample of `invsim {args}` is not what it prints",
                page.display()
            );
            checked += 1;
        }
    }
    assert!(checked >= 2, "only {checked} sample sessions found");
}
