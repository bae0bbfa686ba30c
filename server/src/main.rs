//! `hdnf`: the command line over the HDNF domain library (`hdnf-core`), the service
//! (`hdnf-http`) and, with the `lab` feature (the default), the research tooling (`hdnf-lab`,
//! `hdnf-train`). A thin shell: it parses arguments, reads files, calls the libraries and prints.
//! Bad input exits with code 2 and one stderr line naming the field.

use std::process::ExitCode;

use clap::Parser;

mod cli;
#[cfg(feature = "lab")]
mod lab;
mod policy_file;
mod serve;
#[cfg(feature = "lab")]
mod train;

fn main() -> ExitCode {
    // No input may crash the program with a backtrace: report any bug as one line.
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown".into());
        eprintln!("hdnf: internal error: {msg}");
    }));
    let args = match cli::Cli::try_parse() {
        Ok(a) => a,
        Err(e) if !e.use_stderr() => {
            // --help and --version.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            // One line, like every other input error.
            let text = e.render().to_string();
            let first = text
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("invalid arguments");
            eprintln!(
                "hdnf: {} (see hdnf --help)",
                first.trim_start_matches("error: ")
            );
            return ExitCode::from(2);
        }
    };
    match std::panic::catch_unwind(|| cli::run(args)) {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(cli::CliError::Input(msg))) => {
            eprintln!("hdnf: {msg}");
            ExitCode::from(2)
        }
        Ok(Err(cli::CliError::Other(e))) => {
            eprintln!("hdnf: {e:#}");
            ExitCode::from(1)
        }
        Err(_) => ExitCode::from(101),
    }
}
