//! The documentation's relative links resolve inside the repository (issue 17 item 7: a link
//! to the CLI contract pointed outside the checkout).

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The targets of the Markdown links `[text](target)` of `text`.
fn link_targets(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(k) = rest.find("](") {
        rest = &rest[k + 2..];
        if let Some(end) = rest.find(')') {
            out.push(rest[..end].trim().to_string());
            rest = &rest[end..];
        }
    }
    out
}

#[test]
fn every_relative_link_of_the_docs_resolves() {
    let root = root();
    let mut files: Vec<PathBuf> = vec![root.join("README.md")];
    for dir in ["docs", "crates"] {
        for entry in walk(&root.join(dir)) {
            if entry.extension().is_some_and(|e| e == "md") {
                files.push(entry);
            }
        }
    }
    let mut broken = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for target in link_targets(&text) {
            let path = target.split('#').next().unwrap_or("");
            if path.is_empty() || path.contains("://") || path.starts_with("mailto:") {
                continue;
            }
            // `[x](path "title")`: the path is the first word.
            let path = path.split_whitespace().next().unwrap_or("");
            let resolved = f.parent().unwrap().join(path);
            if !resolved.exists() || !resolved.starts_with(&root) {
                broken.push(format!("{}: {target}", f.display()));
            }
            let canonical = resolved.canonicalize().ok();
            let inside = root.canonicalize().unwrap();
            if canonical.is_some_and(|c| !c.starts_with(&inside)) {
                broken.push(format!(
                    "{}: {target} (outside the repository)",
                    f.display()
                ));
            }
        }
    }
    assert!(
        files.len() > 10,
        "found only {} Markdown files",
        files.len()
    );
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return out;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            if !p.ends_with("target") && !p.ends_with("node_modules") {
                out.extend(walk(&p));
            }
        } else {
            out.push(p);
        }
    }
    out
}
