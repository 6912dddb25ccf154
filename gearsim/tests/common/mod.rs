//! What the gearsim integration tests share: the built `gearsim` binary, its output, fresh
//! temporary folders and the shipped model files.
#![allow(dead_code)] // each test binary uses a part

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use gearsim::source::Format;

/// Runs the built `gearsim` with `args`.
pub fn gearsim(args: &[&str]) -> Output {
    gearsim_on_threads(args, None)
}

/// Runs the built `gearsim` with `args` on a pool of `threads` threads (`RAYON_NUM_THREADS`),
/// or on rayon's default with `None`.
pub fn gearsim_on_threads(args: &[&str], threads: Option<usize>) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_gearsim"));
    command.args(args);
    if let Some(n) = threads {
        command.env("RAYON_NUM_THREADS", n.to_string());
    }
    command.output().expect("cannot start gearsim")
}

/// The standard output of a run that must have succeeded (else the test fails with its
/// standard error).
pub fn ok(o: &Output) -> String {
    assert!(o.status.success(), "{}", stderr(o));
    stdout(o)
}

/// The standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The folder `gearsim-<test binary>-<process id>-<name>` under the system's temporary
/// folder, created if missing (tests running in parallel may share it).
pub fn temp_dir(name: &str) -> PathBuf {
    let test = env!("CARGO_CRATE_NAME");
    let dir = std::env::temp_dir().join(format!("gearsim-{test}-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// [`temp_dir`] emptied of whatever an earlier run with the same process id left there.
pub fn empty_temp_dir(name: &str) -> PathBuf {
    let dir = temp_dir(name);
    std::fs::remove_dir_all(&dir).unwrap();
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The repository's root folder.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The shipped model file `examples/models/<name>`.
pub fn examples_model(name: &str) -> PathBuf {
    repo().join("examples/models").join(name)
}

/// Every model file (`.json`, `.toml`) below `dir`, sorted.
pub fn model_files(dir: &Path) -> Vec<PathBuf> {
    fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                collect(&path, out);
            } else if Format::of(&path).is_some() {
                out.push(path);
            }
        }
    }
    let mut files = vec![];
    collect(dir, &mut files);
    files.sort();
    files
}
