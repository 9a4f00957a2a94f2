//! The build stamp: the crate's version, a hash of the source it was compiled from and the git
//! commit, baked into the library (`rotormodal::BUILD`, `rotormodal::BUILD_COMMIT`) so that the
//! binary (`rotormodal --version`) and the Python package (`rotormodal.build`) say which tree
//! they were built from. Two builds with the same version can give different numbers (a wheel
//! from an older tree); their source hashes differ whenever their library sources do.

use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use std::process::Command;

/// What the numbers depend on: the library's and binary's source, the manifest, the locked
/// dependency versions and this script.
const INPUTS: [&str; 4] = ["src", "Cargo.toml", "Cargo.lock", "build.rs"];

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            files(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// SHA-256 over every input file's path (relative, `/`-separated) and content, in sorted
/// order, so that the same tree gives the same hash on any machine and in any checkout.
fn source_hash(root: &Path) -> String {
    let mut all = Vec::new();
    for name in INPUTS {
        let p = root.join(name);
        if p.is_dir() {
            files(&p, &mut all);
        } else if p.is_file() {
            all.push(p);
        }
    }
    let mut named: Vec<(String, PathBuf)> = all
        .into_iter()
        .filter_map(|p| {
            let rel = p
                .strip_prefix(root)
                .ok()?
                .to_string_lossy()
                .replace('\\', "/");
            Some((rel, p))
        })
        .collect();
    named.sort();
    let mut h = Sha256::new();
    for (rel, p) in named {
        let bytes = std::fs::read(&p).unwrap_or_default();
        h.update((rel.len() as u64).to_le_bytes());
        h.update(rel.as_bytes());
        h.update((bytes.len() as u64).to_le_bytes());
        h.update(&bytes);
    }
    h.finalize()
        .iter()
        .take(6)
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// The commit checked out, `+changes` when the inputs differ from it; `unknown` without git
/// (a source archive).
fn commit(root: &Path) -> String {
    let git = |args: &[&str]| {
        Command::new("git")
            .args(args)
            .current_dir(root)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    match git(&["rev-parse", "--short=9", "HEAD"]) {
        Some(c) if !c.is_empty() => {
            let mut args = vec!["status", "--porcelain", "--"];
            args.extend(INPUTS);
            let changed = git(&args).is_some_and(|s| !s.is_empty());
            if changed {
                format!("{c}+changes")
            } else {
                c
            }
        }
        _ => "unknown".into(),
    }
}

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("set by cargo"));
    for name in INPUTS {
        println!("cargo:rerun-if-changed={name}");
    }
    let version = std::env::var("CARGO_PKG_VERSION").expect("set by cargo");
    let build = format!("{version}+src.{}", source_hash(&root));
    println!("cargo:rustc-env=ROTORMODAL_BUILD={build}");
    println!("cargo:rustc-env=ROTORMODAL_BUILD_COMMIT={}", commit(&root));
}
