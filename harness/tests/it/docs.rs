//! README.md and docs/*.md point only at what the repository has: every relative link names a
//! file in the clone (and every `#anchor` a heading of its page), and no page names a path of
//! one machine or the history of the work.

use crate::common::relative;
use auv_harness::package::workspace_root;
use std::path::{Path, PathBuf};

/// README.md and every page under docs/.
fn pages() -> Vec<PathBuf> {
    let root = workspace_root();
    let mut pages = vec![root.join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root.join("docs"))
        .expect("docs/ exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

/// The targets of the Markdown links and images in `text` (`[..](target)`, `![..](target)`),
/// with their line numbers; code spans and fenced blocks are not links.
fn links(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fenced = false;
    for (n, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            continue;
        }
        // Drop inline code spans, which may hold `](` without being links.
        let plain: String = line
            .split('`')
            .enumerate()
            .filter(|(i, _)| i % 2 == 0)
            .map(|(_, s)| s)
            .collect::<Vec<_>>()
            .join(" ");
        let mut rest = plain.as_str();
        while let Some(i) = rest.find("](") {
            let after = &rest[i + 2..];
            let Some(end) = after.find(')') else { break };
            out.push((n + 1, after[..end].trim().to_string()));
            rest = &after[end..];
        }
    }
    out
}

/// GitHub's anchor of a heading: lower case, spaces to `-`, punctuation other than `-` and
/// `_` dropped.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

fn anchors(page: &Path) -> Vec<String> {
    std::fs::read_to_string(page)
        .unwrap_or_default()
        .lines()
        .filter_map(|l| l.strip_prefix('#'))
        .map(|h| slug(h.trim_start_matches('#')))
        .collect()
}

#[test]
fn every_relative_link_points_into_the_repository() {
    let root = std::fs::canonicalize(workspace_root()).unwrap();
    let mut broken = Vec::new();
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for (line, target) in links(&text) {
            if target.contains("://") || target.starts_with("mailto:") {
                continue;
            }
            let (file, anchor) = match target.split_once('#') {
                Some((f, a)) => (f, Some(a)),
                None => (target.as_str(), None),
            };
            let path = if file.is_empty() {
                page.clone()
            } else {
                page.parent().unwrap().join(file)
            };
            let at = format!("{}:{line}: ({target})", relative(&page));
            match std::fs::canonicalize(&path) {
                Ok(p) if p.starts_with(&root) => {
                    if let Some(a) = anchor {
                        if !anchors(&p).iter().any(|h| h == a) {
                            broken.push(format!("{at}: no heading with anchor #{a}"));
                        }
                    }
                }
                Ok(_) => broken.push(format!("{at}: outside the repository")),
                Err(_) => broken.push(format!("{at}: no such file")),
            }
        }
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

#[test]
fn pages_name_no_machine_path_and_no_work_history() {
    let banned = [
        "/work/",
        "/root/",
        "/home/",
        "this round",
        "on this branch",
        "previously",
        "issue #",
        "shared/",
    ];
    let mut found = Vec::new();
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for (n, line) in text.lines().enumerate() {
            let lower = line.to_lowercase();
            for b in banned {
                if lower.contains(b) {
                    found.push(format!("{}:{}: {b:?}: {line}", relative(&page), n + 1));
                }
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

#[test]
fn the_link_reader_finds_links_and_skips_code() {
    let text = "see [a](docs/a.md) and ![p](x.png#top)\n`[not](a link)`\n```\n[no](c)\n```\n";
    assert_eq!(
        links(text),
        [(1, "docs/a.md".to_string()), (1, "x.png#top".to_string())]
    );
    assert_eq!(slug("The master's algorithm"), "the-masters-algorithm");
}
