//! `softgl grade merge`: the output directories of `softgl grade --shard K/N` runs joined
//! into one (their submission folders copied, one report of every record).

use std::path::Path;

use super::report::Report;
use super::{EXPECTED_FILE, SUBMISSIONS_DIR};

fn copy_tree(from: &Path, to: &Path) -> Result<(), String> {
    std::fs::create_dir_all(to).map_err(|e| format!("cannot create {}: {e}", to.display()))?;
    let entries =
        std::fs::read_dir(from).map_err(|e| format!("cannot read {}: {e}", from.display()))?;
    for entry in entries.flatten() {
        let (src, dst) = (entry.path(), to.join(entry.file_name()));
        if src.is_dir() {
            copy_tree(&src, &dst)?;
        } else {
            std::fs::copy(&src, &dst)
                .map_err(|e| format!("cannot copy {} to {}: {e}", src.display(), dst.display()))?;
        }
    }
    Ok(())
}

/// Merges the shard directories into `out`; a one-line summary.
pub fn merge(shards: &[std::path::PathBuf], out: &Path) -> Result<String, String> {
    let reports: Vec<Report> = shards
        .iter()
        .map(|d| Report::read(d))
        .collect::<Result<_, _>>()?;
    let first = reports.first().ok_or("no shard directories given")?;
    for (r, dir) in reports.iter().zip(shards) {
        if r.class_size != first.class_size || r.tolerance != first.tolerance {
            return Err(format!(
                "{} was graded with another class or tolerance than {}",
                dir.display(),
                shards[0].display()
            ));
        }
    }
    let mut results = Vec::new();
    for (r, dir) in reports.iter().zip(shards) {
        for rec in &r.results {
            if results
                .iter()
                .any(|x: &super::Record| x.position == rec.position)
            {
                return Err(format!(
                    "submission {} is in more than one shard (again in {})",
                    rec.id,
                    dir.display()
                ));
            }
            results.push(rec.clone());
        }
    }
    results.sort_by_key(|r| r.position);
    let missing = first.class_size - results.len();
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let same = |a: &Path, b: &Path| a.canonicalize().ok() == b.canonicalize().ok();
    for (r, dir) in reports.iter().zip(shards) {
        if same(dir, out) {
            continue;
        }
        for rec in &r.results {
            let sub = Path::new(SUBMISSIONS_DIR).join(&rec.id);
            if dir.join(&sub).is_dir() {
                copy_tree(&dir.join(&sub), &out.join(&sub))?;
            }
        }
    }
    if !same(&shards[0], out) {
        std::fs::copy(shards[0].join(EXPECTED_FILE), out.join(EXPECTED_FILE))
            .map_err(|e| format!("cannot copy the expected picture: {e}"))?;
    }
    let merged = Report {
        shard: None,
        results,
        ..first.clone()
    };
    merged.write_all(out)?;
    let mut summary = format!("merged {} shard(s): {}", shards.len(), merged.summary());
    if missing > 0 {
        summary += &format!(
            "; {missing} of the class's {} submissions are in no shard given",
            first.class_size
        );
    }
    Ok(summary)
}
