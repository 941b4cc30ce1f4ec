//! The one form of every line the tool writes to stderr: `kingpin <command>: <what>: <why>`
//! (docs/cli.md, "Conventions"). Commands return `<what>: <why>`; [`error_line`] adds the
//! prefix once, and [`clap_error_line`] puts clap's usage errors into the same form. The
//! library's errors about an option name the flag it came from ([`spectral_error`],
//! [`realize_error`], [`fatigue_error`]).
use clap::error::{ContextKind, ContextValue, ErrorKind};
use kingpin::fatigue::FatigueError;
use kingpin::realize::RealizeError;
use kingpin::spectral::SpectralError;
use std::path::Path;

/// The prefix of every stderr line of `command` (`kingpin` alone before a command is known).
pub fn prefix(command: Option<&str>) -> String {
    match command {
        Some(c) => format!("kingpin {c}: "),
        None => "kingpin: ".to_string(),
    }
}

/// A warning on stderr, in the one form.
pub fn warn(command: &str, message: &str) {
    eprintln!("kingpin {command}: warning: {message}");
}

/// A note on stderr (something the user should know, not a fault), in the one form.
pub fn note(command: &str, message: &str) {
    eprintln!("kingpin {command}: note: {message}");
}

/// The error line of `command`'s error `message`: the prefix is added once, also where a
/// message already begins with the command's name.
pub fn error_line(command: &str, message: &str) -> String {
    let own = format!("{command}: ");
    let message = message.strip_prefix(&own).unwrap_or(message);
    format!("kingpin {command}: {message}")
}

/// A [`SpectralError`] with the CLI flag of the option it names, not the option's own name.
pub fn spectral_error(e: SpectralError) -> String {
    match &e {
        SpectralError::Option { name, message } => match *name {
            "f_max" => format!("--f-max: {message}"),
            "n_points" => format!("--points: {message}"),
            _ => e.to_string(),
        },
        _ => e.to_string(),
    }
}

/// The CLI flag of a realization option named in a [`RealizeError`].
fn realize_flag(name: &str) -> String {
    match name {
        "f_max" => "--f-max".into(),
        "v" => "--speed".into(),
        other => format!("--{other}"),
    }
}

/// A [`RealizeError`] with the CLI flag of the option it names.
pub fn realize_error(e: RealizeError) -> String {
    match e {
        RealizeError::Option { name, message } => format!("{}: {message}", realize_flag(name)),
        other => other.to_string(),
    }
}

/// A fatigue error with the flag it came from; `file` is the input a line number refers to.
pub fn fatigue_error(e: FatigueError, file: Option<&Path>) -> String {
    let flag = |name: &str| match name {
        "k" => "--k".to_string(),
        "N_ref" | "n_ref" => "--n-ref".to_string(),
        "C" | "c" => "--c".to_string(),
        other => format!("--{other}"),
    };
    let file = file.map_or(String::new(), |f| f.display().to_string());
    match e {
        FatigueError::NotPositive { name, value } => {
            format!("{}: {value} must be a finite number > 0", flag(name))
        }
        FatigueError::Invalid { name, message } => format!("{}: {message}", flag(name)),
        FatigueError::MissingColumn { .. } => format!("--column: {file}: {e}"),
        FatigueError::Csv { line, message } => format!("{file}:{line}: {message}"),
        other => other.to_string(),
    }
}

/// The subcommand the arguments name: the first argument after the program that is not a
/// flag (the top level takes no flag with a value), if it is a command.
pub fn command_of(args: &[std::ffi::OsString]) -> Option<String> {
    let cmd = <crate::Cli as clap::CommandFactory>::command();
    let first = args
        .iter()
        .skip(1)
        .find(|a| !a.to_string_lossy().starts_with('-'))?;
    let name = first.to_string_lossy();
    let found = cmd
        .get_subcommands()
        .find(|s| s.get_name() == name || s.get_all_aliases().any(|a| a == name))
        .map(|s| s.get_name().to_string());
    found
}

fn context(e: &clap::Error, kind: ContextKind) -> Vec<&str> {
    match e.get(kind) {
        Some(ContextValue::String(s)) => vec![s.as_str()],
        Some(ContextValue::Strings(v)) => v.iter().map(String::as_str).collect(),
        _ => Vec::new(),
    }
}

/// `--speed <V>` → `--speed`; `<FILE>` → `FILE`.
fn flag_name(arg: &str) -> String {
    let first = arg.split_whitespace().next().unwrap_or(arg);
    first.trim_matches(|c| c == '<' || c == '>').to_string()
}

/// The first sentence of a flag's help, to say what a missing flag is.
fn flag_help(command: Option<&str>, flag: &str) -> Option<String> {
    let top = <crate::Cli as clap::CommandFactory>::command();
    let cmd = top.find_subcommand(command?)?;
    let arg = cmd.get_arguments().find(|a| match a.get_long() {
        Some(l) => flag == format!("--{l}"),
        None => a
            .get_value_names()
            .is_some_and(|v| v.iter().any(|n| n.as_str() == flag)),
    })?;
    let help = arg.get_help()?.to_string();
    // Its first clause: up to a sentence end, a colon or a parenthesis.
    let end = [". ", ": ", " ("]
        .iter()
        .filter_map(|p| help.find(p))
        .min()
        .unwrap_or(help.len());
    Some(help[..end].trim_end_matches('.').to_string())
}

/// Why a value did not parse, in words (the standard parsers' errors are terse).
fn why_invalid(e: &clap::Error, value: &str) -> String {
    use std::error::Error;
    let Some(source) = e.source() else {
        return format!("{value:?} is not valid");
    };
    if source.downcast_ref::<std::num::ParseFloatError>().is_some() {
        return format!("{value:?} is not a number");
    }
    if let Some(p) = source.downcast_ref::<std::num::ParseIntError>() {
        return match p.kind() {
            std::num::IntErrorKind::PosOverflow => format!("{value:?} is too large"),
            _ => format!("{value:?} is not a whole number >= 0"),
        };
    }
    source.to_string()
}

/// A clap usage error as one line `kingpin <command>: <what>: <why>`; `command` is the
/// subcommand of the arguments, if known.
pub fn clap_error_line(e: &clap::Error, command: Option<&str>) -> String {
    let p = prefix(command);
    let arg = context(e, ContextKind::InvalidArg);
    let what = arg.first().map(|a| flag_name(a)).unwrap_or_default();
    let value = context(e, ContextKind::InvalidValue)
        .first()
        .copied()
        .unwrap_or("");
    let help = match command {
        Some(c) => format!("`kingpin {c} --help` lists the flags"),
        None => "`kingpin --help` lists the commands".to_string(),
    };
    let line = match e.kind() {
        ErrorKind::InvalidValue if value.is_empty() => format!("{what}: a value is required"),
        ErrorKind::InvalidValue => {
            let valid = context(e, ContextKind::ValidValue);
            format!("{what}: {value:?} is not one of {}", valid.join(", "))
        }
        ErrorKind::ValueValidation => format!("{what}: {}", why_invalid(e, value)),
        ErrorKind::UnknownArgument => {
            let suggested = context(e, ContextKind::SuggestedArg);
            match suggested.first() {
                Some(s) => format!("{what}: unknown flag; did you mean {}? ({help})", flag_name(s)),
                None => format!("{what}: unknown flag ({help})"),
            }
        }
        ErrorKind::MissingRequiredArgument => {
            let flags: Vec<String> = arg.iter().map(|a| flag_name(a)).collect();
            match (&flags[..], flags.first().and_then(|f| flag_help(command, f))) {
                ([one], Some(about)) => format!("{one}: required ({about})"),
                _ => format!("{}: required", flags.join(", ")),
            }
        }
        ErrorKind::ArgumentConflict => {
            let prior: Vec<String> = context(e, ContextKind::PriorArg)
                .iter()
                .map(|a| flag_name(a))
                .collect();
            if prior.is_empty() || prior.iter().all(|p| *p == what) {
                format!("{what}: given more than once")
            } else {
                format!("{what}: cannot be used with {}", prior.join(", "))
            }
        }
        ErrorKind::InvalidSubcommand => {
            let suggested = context(e, ContextKind::SuggestedSubcommand);
            let name = context(e, ContextKind::InvalidSubcommand)
                .first()
                .copied()
                .unwrap_or("");
            match suggested.is_empty() {
                false => format!(
                    "{name}: unknown command; did you mean {}? ({help})",
                    suggested.join(" or ")
                ),
                true => format!("{name}: unknown command ({help})"),
            }
        }
        ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            format!("a command is required ({help})")
        }
        ErrorKind::TooManyValues | ErrorKind::WrongNumberOfValues | ErrorKind::TooFewValues
            if !what.is_empty() =>
        {
            format!(
                "{what}: takes no value{}",
                if value.is_empty() {
                    String::new()
                } else {
                    format!(" ({value:?} given)")
                }
            )
        }
        ErrorKind::NoEquals => format!("{what}: give the value as {what}=VALUE"),
        _ => {
            // Anything else: clap's own sentence, without its "error: " and usage lines.
            let text = e.render().to_string();
            let first = text.lines().next().unwrap_or("").trim();
            first.strip_prefix("error: ").unwrap_or(first).to_string()
        }
    };
    format!("{p}{line}")
}
