//! Build script: a fingerprint of the core's own sources, exposed as [`crate::BUILD_ID`], so
//! that a checkpoint written by one build of the core is refused by another (the version
//! number alone does not change between commits).

use std::fs;
use std::path::{Path, PathBuf};

/// FNV-1a, 64 bit: stable across Rust versions (unlike `DefaultHasher`).
fn fnv1a(hash: &mut u64, bytes: &[u8]) {
    for &b in bytes {
        *hash ^= u64::from(b);
        *hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into()));
    let src = root.join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let mut hash = 0xcbf2_9ce4_8422_2325_u64;
    for f in &files {
        let rel = f.strip_prefix(&root).unwrap_or(f);
        // '/' whatever the platform, so the id does not depend on it
        let name: Vec<String> = rel
            .components()
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect();
        fnv1a(&mut hash, name.join("/").as_bytes());
        fnv1a(&mut hash, &[0]);
        // line endings normalised: a checkout with CRLF is the same source
        let text = fs::read(f).unwrap_or_default();
        let text: Vec<u8> = text.into_iter().filter(|&b| b != b'\r').collect();
        fnv1a(&mut hash, &text);
        fnv1a(&mut hash, &[0]);
    }
    println!("cargo:rustc-env=SPHWAVE_CORE_SOURCE_HASH={hash:016x}");
    println!("cargo:rerun-if-changed=src");
    println!("cargo:rerun-if-changed=build.rs");
}
