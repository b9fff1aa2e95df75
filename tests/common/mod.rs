//! Helpers shared by the integration tests that drive the binaries.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Run `seqasub` with these arguments, without colour.
pub fn seqasub(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_seqasub"))
        .args(args)
        .env("NO_COLOR", "1")
        .output()
        .expect("run seqasub")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
pub mod soundness;
