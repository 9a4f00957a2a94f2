//! What the command line says about itself, generated from its clap definition so that it
//! cannot drift from the flags: shell completions (clap_complete), man pages (clap_mangen) and
//! the Markdown command reference `docs/commands.md`.

use anyhow::{Context, Result};
use clap::{Arg, ArgAction, Args, Command};
use std::fmt::Write as _;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct CompletionsArgs {
    /// The shell to complete for; e.g. `source <(rotormodal completions bash)`, or write the
    /// output to the shell's completion directory.
    #[arg(value_enum)]
    shell: clap_complete::Shell,
}

#[derive(Args, Debug)]
pub struct ManArgs {
    /// Write rotormodal.1 and one page per subcommand (rotormodal-run.1, ...) into DIR
    /// instead of printing rotormodal.1.
    #[arg(long, value_name = "DIR", conflicts_with = "markdown")]
    out: Option<PathBuf>,
    /// Print the command reference as Markdown (docs/commands.md is this output).
    #[arg(long)]
    markdown: bool,
}

/// Prints the completion script for `a.shell`.
pub fn completions(a: &CompletionsArgs, mut cmd: Command) -> Result<()> {
    let mut out = Vec::new();
    clap_complete::generate(a.shell, &mut cmd, "rotormodal", &mut out);
    super::emit(&String::from_utf8_lossy(&out))
}

/// Prints the man page, writes one per subcommand, or prints the Markdown reference.
pub fn man(a: &ManArgs, cmd: Command) -> Result<()> {
    if a.markdown {
        return super::emit(&markdown(cmd));
    }
    let Some(dir) = &a.out else {
        return super::emit(&String::from_utf8_lossy(&one_page(cmd)?));
    };
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut cmd = cmd;
    cmd.build();
    let mut pages = vec![("rotormodal.1".to_string(), roff(&cmd)?)];
    for sub in visible_subcommands(&cmd) {
        let name = format!("rotormodal-{}", sub.get_name());
        let page = sub
            .clone()
            .display_name(name.clone())
            .bin_name(format!("rotormodal {}", sub.get_name()))
            .version(env!("CARGO_PKG_VERSION"));
        pages.push((format!("{name}.1"), roff(&page)?));
    }
    for (file, bytes) in pages {
        let p = dir.join(&file);
        std::fs::write(&p, bytes).with_context(|| format!("cannot write {}", p.display()))?;
    }
    Ok(())
}

/// One of clap_mangen's renderings of a section.
type Section = fn(&clap_mangen::Man, &mut dyn std::io::Write) -> std::io::Result<()>;

/// The whole reference in one page (what `man` prints): rotormodal(1)'s sections, then a
/// section per subcommand with its synopsis, description and every option, so that
/// `rotormodal man | man -l -` documents every flag.
fn one_page(mut cmd: Command) -> Result<Vec<u8>> {
    cmd.build();
    let main = clap_mangen::Man::new(cmd.clone());
    let mut out = Vec::new();
    let sections: [Section; 5] = [
        clap_mangen::Man::render_title,
        clap_mangen::Man::render_name_section,
        clap_mangen::Man::render_synopsis_section,
        clap_mangen::Man::render_description_section,
        clap_mangen::Man::render_options_section,
    ];
    for render in sections {
        part(&mut out, |w| render(&main, w), None)?;
    }
    part(&mut out, |w| main.render_subcommands_section(w), None)?;
    for sub in visible_subcommands(&cmd) {
        let name = format!("rotormodal {}", sub.get_name());
        let page = clap_mangen::Man::new(
            sub.clone()
                .bin_name(name.clone())
                .display_name(name.clone()),
        );
        out.extend_from_slice(format!(".SH \"{}\"\n", name.to_uppercase()).as_bytes());
        part(
            &mut out,
            |w| page.render_synopsis_section(w),
            Some("Synopsis"),
        )?;
        part(
            &mut out,
            |w| page.render_description_section(w),
            Some("Description"),
        )?;
        part(
            &mut out,
            |w| page.render_options_section(w),
            Some("Options"),
        )?;
    }
    part(&mut out, |w| main.render_version_section(w), None)?;
    Ok(out)
}

/// One rendered section appended to `out`, without the preamble each rendering repeats; with
/// `sub`, its `.SH` heading becomes a `.SS` of that name (a part of a subcommand's section).
fn part(
    out: &mut Vec<u8>,
    render: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
    sub: Option<&str>,
) -> Result<()> {
    let mut bytes = Vec::new();
    render(&mut bytes).context("cannot render the man page")?;
    let text = String::from_utf8_lossy(&bytes);
    let preamble = !out.is_empty();
    for line in text.lines() {
        if preamble && (line.starts_with(".ie \\n(.g") || line.starts_with(".el .ds Aq")) {
            continue;
        }
        let line = match (sub, line.strip_prefix(".SH ")) {
            (Some(name), Some(_)) => format!(".SS {name}"),
            _ => line.to_string(),
        };
        out.extend_from_slice(line.as_bytes());
        out.push(b'\n');
    }
    Ok(())
}

fn roff(cmd: &Command) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    clap_mangen::Man::new(cmd.clone())
        .render(&mut out)
        .context("cannot render the man page")?;
    Ok(out)
}

/// Subcommands a user sees (not clap's `help`).
fn visible_subcommands(cmd: &Command) -> impl Iterator<Item = &Command> {
    cmd.get_subcommands()
        .filter(|s| !s.is_hide_set() && s.get_name() != "help")
}

/// The command reference: the global options, then every subcommand with its usage, its
/// description and every argument (flags, value names, defaults, choices).
pub fn markdown(mut cmd: Command) -> String {
    cmd.build();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Command reference\n\n<!-- Generated by `rotormodal man --markdown > docs/commands.md`; do not edit by hand. \
         tests/command_reference.rs fails when this file and the program disagree. -->\n"
    );
    if let Some(about) = cmd.get_about() {
        let _ = writeln!(s, "{about}\n");
    }
    let _ = writeln!(s, "```\n{}\n```\n", usage(&mut cmd));
    let _ = writeln!(s, "Options of every command:\n");
    for arg in cmd.get_arguments().filter(|a| !a.is_hide_set()) {
        let _ = writeln!(s, "{}", argument(arg));
    }
    let _ = writeln!(s, "\nCommands:\n");
    for sub in visible_subcommands(&cmd) {
        let about = sub.get_about().map(|a| a.to_string()).unwrap_or_default();
        let _ = writeln!(s, "- [`{0}`](#rotormodal-{0}): {1}", sub.get_name(), about);
    }
    let subs: Vec<Command> = visible_subcommands(&cmd).cloned().collect();
    for mut sub in subs {
        let _ = writeln!(s, "\n## rotormodal {}\n", sub.get_name());
        if let Some(about) = sub.get_long_about().or(sub.get_about()) {
            let _ = writeln!(s, "{about}\n");
        }
        let _ = writeln!(s, "```\n{}\n```\n", usage(&mut sub));
        for arg in sub
            .get_arguments()
            .filter(|a| !a.is_hide_set() && !a.is_global_set())
        {
            let _ = writeln!(s, "{}", argument(arg));
        }
    }
    s
}

fn usage(cmd: &mut Command) -> String {
    let u = cmd.render_usage().to_string();
    u.strip_prefix("Usage: ").unwrap_or(&u).to_string()
}

/// One argument as a list item: its flags and value name, its help, default and choices.
fn argument(arg: &Arg) -> String {
    let takes_value = !matches!(
        arg.get_action(),
        ArgAction::SetTrue
            | ArgAction::SetFalse
            | ArgAction::Count
            | ArgAction::Help
            | ArgAction::Version
    );
    let value = arg
        .get_value_names()
        .map(|v| {
            v.iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        })
        .unwrap_or_else(|| arg.get_id().to_string().to_uppercase());
    let mut names = Vec::new();
    if let Some(c) = arg.get_short() {
        names.push(format!("-{c}"));
    }
    if let Some(l) = arg.get_long() {
        names.push(format!("--{l}"));
    }
    let head = if names.is_empty() {
        format!("`{value}`")
    } else if takes_value {
        format!("`{} <{value}>`", names.join(", "))
    } else {
        format!("`{}`", names.join(", "))
    };
    let help = arg
        .get_long_help()
        .or(arg.get_help())
        .map(|h| h.to_string().replace('\n', " "))
        .unwrap_or_default();
    let mut extra = Vec::new();
    let defaults: Vec<String> = arg
        .get_default_values()
        .iter()
        .map(|d| d.to_string_lossy().into_owned())
        .collect();
    if takes_value && !defaults.is_empty() {
        extra.push(format!("default: `{}`", defaults.join(",")));
    }
    let choices: Vec<String> = arg
        .get_possible_values()
        .iter()
        .filter(|p| !p.is_hide_set())
        .map(|p| format!("`{}`", p.get_name()))
        .collect();
    if !choices.is_empty() && takes_value {
        extra.push(format!("one of {}", choices.join(", ")));
    }
    if matches!(arg.get_action(), ArgAction::Append) && !help.contains("Repeatable") {
        extra.push("repeatable".into());
    }
    match (help.is_empty(), extra.is_empty()) {
        (_, true) => format!("- {head}: {help}"),
        (true, false) => format!("- {head}: {}", extra.join("; ")),
        (false, false) => format!("- {head}: {help} ({})", extra.join("; ")),
    }
}
