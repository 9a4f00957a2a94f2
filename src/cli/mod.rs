//! Argument parsing and dispatch. Everything that computes lives in the library.

mod campbell;
mod compare;
mod diagnose;
mod identify;
mod mac;
mod modes;
pub mod paint;
mod peaks;
mod points;
pub mod progress;
mod reference;
mod run;
mod runup;
mod runup_campbell;
mod runup_checks;
mod runup_identify;
mod scan;
mod signal_args;
mod spectrum;
mod synth;
mod synth_runup;
pub mod vocabulary;

use anyhow::Result;
use clap::{Args, Parser, Subcommand, ValueEnum};
use rotormodal::model::{ModelError, Rotor};
use rotormodal::report::Format;
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "rotormodal",
    version = rotormodal::BUILD_LINE,
    about = "Experimental modal testing of rotors: hammer recordings to measured natural frequencies, exact Timoshenko rotor models, parameter identification and a verified-model report"
)]
struct Cli {
    /// No progress bars or step lines on stderr (warnings and errors are still printed);
    /// twice (`-qq`) no warnings or notes either: errors only.
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    quiet: u8,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// A test campaign end to end: recordings to Tables 2, 5 and 6 and a report.
    Run(run::RunArgs),
    /// Natural frequencies (and mode shapes) of a rotor file, exact Timoshenko solution.
    Modes(modes::ModesArgs),
    /// h(ω) = 1/cond Q and q(ω) = det Q over a band (paper Fig. 6/7).
    Scan(scan::ScanArgs),
    /// Exact frequencies beside the FE cross-check or a reference list (paper Table 4 style).
    Compare(compare::CompareArgs),
    /// Spectrum of a recording (and H1, H2, coherence with a force channel) as CSV and SVG.
    Spectrum(spectrum::SpectrumArgs),
    /// Measured natural frequencies and damping from hammer recordings (paper Table 2).
    Peaks(peaks::PeaksArgs),
    /// Identify rotor parameters from measured frequencies (paper Tables 5 and 6).
    Identify(identify::IdentifyArgs),
    /// Run-up and coast-down recordings: order tracking, Bode and polar data, critical speeds
    /// with API 684 amplification factors and margins, whirl of a probe pair, against a model.
    Runup(runup::RunupArgs),
    /// Make a hammer-test recording of a rotor model (modal superposition).
    Synth(synth::SynthArgs),
    /// Whirl frequencies against running speed, critical speeds and a Campbell plot.
    Campbell(campbell::CampbellArgs),
    /// Propose measuring points that tell a rotor's first modes apart (AutoMAC), and what
    /// shapes there would tell about free parameters.
    Points(points::PointsArgs),
    /// Cross-MAC of two campaigns' measured shapes at their shared points: which modes of a
    /// later test are the baseline's, and how far each moved.
    Mac(mac::MacArgs),
    /// Compare later test campaigns with a baseline: significant frequency shifts, parameter
    /// changes, shifts against the angle (paper section 6, Fig. 9).
    Diagnose(diagnose::DiagnoseArgs),
    /// Print a shell completion script (bash, zsh, fish, powershell, elvish).
    Completions(reference::CompletionsArgs),
    /// Print the man page (roff), write one per subcommand with --out, or the Markdown
    /// command reference with --markdown.
    Man(reference::ManArgs),
}

/// The rotor file and its overrides, shared by every command that reads a rotor.
#[derive(Args, Debug, Clone)]
pub struct RotorArgs {
    /// Rotor description (TOML; see docs/formats.md).
    pub rotor: PathBuf,
    /// Override a number by its dotted path, e.g. `--set materials.armature.density=6035`
    /// or `--set shaft.left.k_w=1e8` (lengths in the file's units). Repeatable.
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<String>,
}

impl RotorArgs {
    /// The rotor for a command that solves it at rest: support damping, which only
    /// `campbell` uses, gets a warning rather than being dropped silently.
    pub fn load(&self) -> Result<Rotor> {
        let rotor = self.load_with_damping()?;
        if rotor.is_damped() {
            paint::warn(format_args!(
                "{}: stations carry support damping (c_w, c_theta); only `campbell` uses it, these results are for the undamped rotor",
                self.rotor.display()
            ));
        }
        Ok(rotor)
    }

    /// The rotor, damping and all (for `campbell`).
    pub fn load_with_damping(&self) -> Result<Rotor> {
        use anyhow::Context;
        self.spec()?
            .build()
            .with_context(|| self.rotor.display().to_string())
    }

    /// The rotor file with the `--set` overrides applied, before validation.
    pub fn spec(&self) -> Result<rotormodal::model::RotorSpec> {
        let mut spec = rotormodal::model::RotorSpec::from_file(&self.rotor)?;
        for (k, v) in self.sets()? {
            spec.set(&k, &v)?;
        }
        Ok(spec)
    }

    fn sets(&self) -> Result<Vec<(String, String)>> {
        let mut sets = Vec::new();
        for s in &self.set {
            let (k, v) = s.split_once('=').ok_or_else(|| ModelError::BadSet {
                path: s.clone(),
                message: "expected PATH=VALUE, e.g. shaft.left.k_w=1e8".into(),
            })?;
            sets.push((k.trim().to_string(), v.trim().to_string()));
        }
        Ok(sets)
    }
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum FormatArg {
    Text,
    Json,
    Csv,
    Markdown,
}

impl From<FormatArg> for Format {
    fn from(f: FormatArg) -> Format {
        match f {
            FormatArg::Text => Format::Text,
            FormatArg::Json => Format::Json,
            FormatArg::Csv => Format::Csv,
            FormatArg::Markdown => Format::Markdown,
        }
    }
}

/// Runs the command line; returns the process exit code (0 ok, 2 bad input, 1 internal).
pub fn main() -> i32 {
    let cli = match parse() {
        Ok(c) => c,
        Err(Parsed::NotFinite(e)) => {
            eprintln!("{} {e}", paint::error_word());
            return 2;
        }
        Err(Parsed::Clap(e)) => {
            // Help and version go to stdout: a full disk or closed pipe there is an output
            // the user can fix, as for every other output (exit 2).
            if e.print().is_err() {
                return 2;
            }
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    progress::set_quiet(cli.quiet);
    // A campaign file's user thinks in its keys, everyone else in flags.
    if !matches!(
        cli.command,
        Command::Run(_) | Command::Diagnose(_) | Command::Mac(_)
    ) {
        vocabulary::use_flags();
    }
    let result = match cli.command {
        Command::Run(a) => run::run(&a),
        Command::Modes(a) => modes::run(&a),
        Command::Campbell(a) => campbell::run(&a),
        Command::Scan(a) => scan::run(&a),
        Command::Compare(a) => compare::run(&a),
        Command::Spectrum(a) => spectrum::run(&a),
        Command::Peaks(a) => peaks::run(&a),
        Command::Identify(a) => identify::run(&a),
        Command::Runup(a) => runup::run(&a),
        Command::Synth(a) => synth::run(&a),
        Command::Points(a) => points::run(&a),
        Command::Mac(a) => mac::run(&a),
        Command::Diagnose(a) => diagnose::run(&a),
        Command::Completions(a) => {
            reference::completions(&a, <Cli as clap::CommandFactory>::command())
        }
        Command::Man(a) => reference::man(&a, <Cli as clap::CommandFactory>::command()),
    };
    match result {
        Ok(()) => 0,
        // The reader went away (`| head`): what it wanted, it has. End quietly, as cat and
        // ripgrep do.
        Err(e)
            if e.chain()
                .any(|c| c.downcast_ref::<StdoutClosed>().is_some()) =>
        {
            0
        }
        Err(e) => {
            eprintln!("{} {}", paint::error_word(), error_text(&e));
            exit_code(&e)
        }
    }
}

/// Why the command line was not parsed.
enum Parsed {
    /// Clap's own error (or help and version).
    Clap(clap::Error),
    /// A number flag given NaN or an infinity.
    NotFinite(UsageError),
}

/// The command line, with every number flag finite: no flag means anything at NaN or ±inf
/// (a band, a threshold, a rate), and clap's `f64` parser takes them.
fn parse() -> Result<Cli, Parsed> {
    use clap::{CommandFactory, FromArgMatches};
    let command = Cli::command();
    let matches = command.clone().try_get_matches().map_err(Parsed::Clap)?;
    refuse_non_finite(&command, &matches).map_err(Parsed::NotFinite)?;
    Cli::from_arg_matches(&matches).map_err(Parsed::Clap)
}

/// The first `f64` argument of `matches` (or of its subcommand) that is not finite, as an
/// error naming its flag and the value.
fn refuse_non_finite(
    command: &clap::Command,
    matches: &clap::ArgMatches,
) -> Result<(), UsageError> {
    for arg in command.get_arguments() {
        let Ok(Some(values)) = matches.try_get_many::<f64>(arg.get_id().as_str()) else {
            continue;
        };
        if let Some(v) = values.copied().find(|v| !v.is_finite()) {
            let flag = arg
                .get_long()
                .map_or_else(|| format!("<{}>", arg.get_id()), |l| format!("--{l}"));
            return Err(UsageError(format!(
                "{flag}: expected a finite number, found {v}"
            )));
        }
    }
    if let Some((name, sub)) = matches.subcommand() {
        if let Some(c) = command.find_subcommand(name) {
            refuse_non_finite(c, sub)?;
        }
    }
    Ok(())
}

/// Standard output was closed by its reader (a broken pipe).
#[derive(Debug, thiserror::Error)]
#[error("standard output closed")]
pub struct StdoutClosed;

/// Writes `text` to standard output; a closed pipe is [`StdoutClosed`], not a panic.
pub fn emit(text: &str) -> Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(StdoutClosed.into()),
        Err(e) => Err(anyhow::Error::new(e).context("cannot write to standard output")),
    }
}

/// The error and its causes joined by `: `, each said once: a library error that already
/// quotes its source (`x.csv: cannot read the file: No such file`) is not followed by that
/// source again, nor is an anyhow context that repeats its cause.
pub fn error_text(e: &anyhow::Error) -> String {
    let mut out = String::new();
    for cause in e.chain() {
        let text = cause.to_string();
        if text.is_empty() || out.contains(&text) {
            continue;
        }
        if !out.is_empty() {
            out.push_str(": ");
        }
        out.push_str(&text);
    }
    out
}

/// 2 when the first cause the library (or the command line) classifies is the input's fault,
/// or an operating-system error (a file missing, a directory not writable: the user's to
/// fix), else 1.
fn exit_code(e: &anyhow::Error) -> i32 {
    // An operating-system cause anywhere in the chain decides, whatever a library error above
    // it says (a recording that cannot be written is no bad input, but its folder is the
    // user's to make).
    if e.chain()
        .any(|c| c.downcast_ref::<std::io::Error>().is_some())
    {
        return 2;
    }
    let input = e.chain().find_map(|cause| {
        rotormodal::error::is_input_error(cause)
            .or_else(|| cause.downcast_ref::<UsageError>().map(|_| true))
    });
    if input == Some(true) {
        2
    } else {
        1
    }
}

/// `--format csv` for a command whose output is prose and several tables: refused before any
/// work, naming the formats it has.
pub fn refuse_csv(command: &str, format: FormatArg) -> Result<()> {
    if format == FormatArg::Csv {
        return Err(UsageError(format!(
            "--format csv: `{command}` prints several tables and prose; its formats are text, json and markdown (json holds every table)"
        ))
        .into());
    }
    Ok(())
}

/// A command-line value that is wrong (exit code 2).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);

/// Writes `text` to `path`, or to stdout when `path` is None.
pub fn write_or_print(path: Option<&PathBuf>, text: &str) -> Result<()> {
    use anyhow::Context;
    match path {
        Some(p) => std::fs::write(p, text).with_context(|| format!("cannot write {}", p.display())),
        None => emit(text),
    }
}
