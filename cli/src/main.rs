//! `kingpin`: command-line front end of the core. Errors go to stderr, exit status 2.
use std::process::ExitCode;

fn main() -> ExitCode {
    kingpin_cli::main_with(std::env::args_os())
}
