//! What is graded: the submissions found in the paths given, each with an id that names
//! its output folder (unique, stable whatever the shard), and the deterministic split of
//! the sorted list into shards.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// One student's program: one or more sources.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Submission {
    /// Unique among the submissions of the run; the name of its output folder.
    pub id: String,
    pub sources: Vec<PathBuf>,
}

fn is_source(p: &Path) -> bool {
    p.is_file()
        && p.extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| matches!(e, "c" | "cpp" | "cc" | "cxx" | "C" | "c++"))
}

fn sorted_entries(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("cannot read {}: {e}", dir.display()))?
        .flatten()
        .map(|e| e.path())
        .collect();
    v.sort();
    Ok(v)
}

/// Letters, digits, `-`, `_` and `.` kept; anything else becomes `_`.
fn sanitize(s: &str) -> String {
    let t: String = s
        .chars()
        .map(|c| match c {
            'a'..='z' | 'A'..='Z' | '0'..='9' | '-' | '_' | '.' => c,
            _ => '_',
        })
        .collect();
    match t.trim_matches('.') {
        "" => "submission".into(),
        t => t.to_string(),
    }
}

/// The submissions in `inputs`: a source file is one; a folder holding sources is one (all
/// its sources); a folder holding folders (a class) gives one per sub-folder with sources
/// and one per loose source file. Sorted by path; ids from the names, made unique with
/// `-2`, `-3`, … in that order.
pub fn discover(inputs: &[PathBuf]) -> Result<Vec<Submission>, String> {
    let mut found: Vec<(PathBuf, Vec<PathBuf>)> = Vec::new();
    for input in inputs {
        if is_source(input) {
            found.push((input.clone(), vec![input.clone()]));
            continue;
        }
        if !input.is_dir() {
            return Err(format!(
                "{}: not a C/C++ source file or a folder",
                input.display()
            ));
        }
        let entries = sorted_entries(input)?;
        let sources: Vec<PathBuf> = entries.iter().filter(|p| is_source(p)).cloned().collect();
        let folders: Vec<&PathBuf> = entries.iter().filter(|p| p.is_dir()).collect();
        if !sources.is_empty() && folders.is_empty() {
            found.push((input.clone(), sources));
            continue;
        }
        for s in sources {
            found.push((s.clone(), vec![s]));
        }
        for f in folders {
            let inner: Vec<PathBuf> = sorted_entries(f)?
                .into_iter()
                .filter(|p| is_source(p))
                .collect();
            if !inner.is_empty() {
                found.push((f.clone(), inner));
            }
        }
    }
    found.sort();
    found.dedup();
    let mut taken = std::collections::HashSet::new();
    let mut out = Vec::with_capacity(found.len());
    for (path, sources) in found {
        let name = match path.is_file() {
            true => path.file_stem(),
            false => path.file_name(),
        }
        .map(|n| sanitize(&n.to_string_lossy()))
        .unwrap_or_else(|| "submission".into());
        let mut id = name.clone();
        let mut k = 2;
        while !taken.insert(id.to_ascii_lowercase()) {
            id = format!("{name}-{k}");
            k += 1;
        }
        out.push(Submission { id, sources });
    }
    if out.is_empty() {
        return Err("no submissions found (C/C++ sources or folders of them)".into());
    }
    Ok(out)
}

/// Shard K of N (1-based): the submissions at sorted positions i with i mod N = K − 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    pub fn parse(s: &str) -> Result<Shard, String> {
        let bad = || format!("expected K/N with 1 ≤ K ≤ N, e.g. 2/8, not '{s}'");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    pub fn takes(&self, position: usize) -> bool {
        position % self.count == self.index - 1
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_split_every_position_once() {
        let shards: Vec<Shard> = (1..=3)
            .map(|k| Shard::parse(&format!("{k}/3")).unwrap())
            .collect();
        for i in 0..10 {
            assert_eq!(shards.iter().filter(|s| s.takes(i)).count(), 1);
        }
        assert!(Shard::parse("0/3").is_err() && Shard::parse("4/3").is_err());
        assert!(Shard::parse("x").is_err());
    }

    #[test]
    fn names_become_unique_ids() {
        assert_eq!(sanitize("Anna Maria (v2)"), "Anna_Maria__v2_");
        assert_eq!(sanitize(".."), "submission");
    }
}
