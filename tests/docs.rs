//! The README and docs/ stand on their own: every relative link resolves to a file of the
//! repository, nothing points outside it, and the pages the README promises exist.

use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn pages() -> Vec<PathBuf> {
    let mut v = vec![Path::new(ROOT).join("README.md")];
    for e in std::fs::read_dir(Path::new(ROOT).join("docs")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "md") {
            v.push(p);
        }
    }
    v.sort();
    v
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
