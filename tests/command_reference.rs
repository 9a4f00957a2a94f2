//! The command line's self-descriptions agree with `--help`: the Markdown reference in
//! docs/commands.md, the man pages and the shell completions. The subcommands and flags are
//! read from `--help` (what a user sees), independently of the generator, so a subcommand or
//! flag added without regenerating docs/commands.md fails here.
mod common;

use std::collections::BTreeMap;

const REGENERATE: &str = "regenerate it: cargo run --release -- man --markdown > docs/commands.md";

/// The subcommands listed by `rotormodal --help` (less `help`).
fn subcommands() -> Vec<String> {
    let (code, out, err) = common::cli(&["--help"]);
    assert_eq!(code, Some(0), "{err}");
    let text = String::from_utf8(out).unwrap();
    let list: Vec<String> = text
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .filter(|n| n != "help")
        .collect();
    assert!(list.len() >= 12, "only {list:?} in --help");
    list
}

/// Every `-x` and `--long-flag` that `rotormodal SUB --help` prints in its option lines.
fn flags(sub: &str) -> Vec<String> {
    let (code, out, err) = common::cli(&[sub, "--help"]);
    assert_eq!(code, Some(0), "{sub}: {err}");
    let text = String::from_utf8(out).unwrap();
    let mut found = Vec::new();
    for line in text.lines().skip_while(|l| !l.starts_with("Options:")) {
        let head = line.trim_start();
        // An option line starts with its flags: `-q, --quiet`, `--out <DIR>`; a line of a
        // flag's long help that mentions another flag ("With --uff: …") is none.
        if !head.starts_with('-') {
            continue;
        }
        for word in head.split_whitespace().take(2) {
            // `-q, --quiet...`: a flag that may be repeated ends in an ellipsis.
            let word = word.trim_end_matches(',').trim_end_matches("...");
            let is_flag = (word.starts_with("--") && word.len() > 2)
                || (word.len() == 2 && word.starts_with('-'));
            if is_flag {
                found.push(word.to_string());
            }
        }
    }
    assert!(found.contains(&"--help".to_string()), "{sub}: {found:?}");
    found
}

/// docs/commands.md cut into its subcommand sections.
fn reference_sections() -> BTreeMap<String, String> {
    let text = std::fs::read_to_string(common::repo("docs/commands.md")).unwrap();
    let mut sections = BTreeMap::new();
    for part in text.split("\n## rotormodal ").skip(1) {
        let (name, body) = part.split_once('\n').unwrap_or((part, ""));
        sections.insert(name.trim().to_string(), body.to_string());
    }
    sections
}

#[test]
fn every_subcommand_and_flag_of_help_appears_in_the_command_reference() {
    let sections = reference_sections();
    for sub in subcommands() {
        let body = sections
            .get(&sub)
            .unwrap_or_else(|| panic!("docs/commands.md has no section for `{sub}`; {REGENERATE}"));
        for flag in flags(&sub) {
            // Flags are written `-q, --quiet` or `--out <DIR>` inside backticks; global ones
            // (-q, --quiet) are listed once at the top, shared by all.
            let shown = body.contains(&format!("`{flag}"))
                || body.contains(&format!(", {flag}"))
                || body.contains(&format!("{flag} <"))
                || body.contains(&format!("{flag}`"));
            let global =
                ["-q", "--quiet", "-h", "--help", "-V", "--version"].contains(&flag.as_str());
            assert!(
                shown || global,
                "`rotormodal {sub} {flag}` is missing from docs/commands.md; {REGENERATE}"
            );
        }
    }
}

#[test]
fn the_command_reference_is_what_the_generator_prints_now() {
    let (code, out, err) = common::cli(&["man", "--markdown"]);
    assert_eq!(code, Some(0), "{err}");
    let file = std::fs::read_to_string(common::repo("docs/commands.md")).unwrap();
    assert!(
        String::from_utf8(out).unwrap() == file,
        "docs/commands.md differs from `rotormodal man --markdown`; {REGENERATE}"
    );
}

#[test]
fn the_man_page_names_every_subcommand_and_each_subcommand_page_every_flag() {
    let (code, out, err) = common::cli(&["man"]);
    assert_eq!(code, Some(0), "{err}");
    let page = String::from_utf8(out).unwrap();
    assert!(page.contains(".TH rotormodal 1"), "not a man page: {page}");
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let (code, _, err) = common::cli(&["man", "--out", d]);
    assert_eq!(code, Some(0), "{err}");
    for sub in subcommands() {
        // roff escapes the hyphen: rotormodal\-run(1).
        assert!(
            page.contains(&format!("rotormodal\\-{}(1)", sub.replace('-', "\\-"))),
            "rotormodal(1) does not list `{sub}`"
        );
        let sub_page = std::fs::read_to_string(dir.path().join(format!("rotormodal-{sub}.1")))
            .unwrap_or_else(|e| panic!("rotormodal-{sub}.1: {e}"));
        for flag in flags(&sub) {
            let escaped = flag.replace('-', "\\-");
            assert!(
                sub_page.contains(&format!("\\fB{escaped}\\fR")),
                "rotormodal-{sub}(1) lacks {flag}"
            );
        }
    }
}

#[test]
fn the_man_page_on_stdout_has_a_section_with_every_flag_of_every_subcommand() {
    let (code, out, err) = common::cli(&["man"]);
    assert_eq!(code, Some(0), "{err}");
    let page = String::from_utf8(out).unwrap();
    assert_eq!(page.matches(".TH ").count(), 1, "one page, one title");
    for sub in subcommands() {
        let head = format!(".SH \"ROTORMODAL {}\"", sub.to_uppercase());
        let section = page
            .split_once(&head)
            .map(|(_, rest)| rest.split("\n.SH ").next().unwrap_or(rest))
            .unwrap_or_else(|| panic!("`rotormodal man` has no section {head}"));
        for flag in flags(&sub) {
            let escaped = flag.replace('-', "\\-");
            let global = ["-q", "--quiet"].contains(&flag.as_str());
            assert!(
                global || section.contains(&format!("\\fB{escaped}\\fR")),
                "`rotormodal man`'s section of `{sub}` lacks {flag}"
            );
        }
    }
}

#[test]
fn bash_completion_loads_in_bash_and_completes_subcommands_and_flags() {
    let (code, script, err) = common::cli(&["completions", "bash"]);
    assert_eq!(code, Some(0), "{err}");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("rotormodal.bash");
    std::fs::write(&path, script).unwrap();
    // Source it, check that `complete` knows the command, and ask the completion function
    // what follows `rotormodal ru` and `rotormodal run --ke`, as bash would on TAB.
    let probe = format!(
        "set -e; source '{}'; complete -p rotormodal; \
         COMP_WORDS=(rotormodal ru); COMP_CWORD=1; COMP_LINE='rotormodal ru'; COMP_POINT=13; \
         _rotormodal rotormodal ru rotormodal; echo \"subcommands: ${{COMPREPLY[*]}}\"; \
         COMP_WORDS=(rotormodal run --ke); COMP_CWORD=2; COMP_LINE='rotormodal run --ke'; COMP_POINT=19; \
         _rotormodal rotormodal --ke run; echo \"flags: ${{COMPREPLY[*]}}\"",
        path.display()
    );
    let out = std::process::Command::new("bash")
        .args(["--norc", "--noprofile", "-c", &probe])
        .output()
        .expect("bash runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains("-F _rotormodal rotormodal"), "{text}");
    assert!(text.contains("subcommands: run"), "{text}");
    assert!(text.contains("flags: --keep-going"), "{text}");
}

#[test]
fn completions_for_zsh_fish_and_powershell_name_every_subcommand() {
    let subs = subcommands();
    for shell in ["zsh", "fish", "powershell"] {
        let (code, script, err) = common::cli(&["completions", shell]);
        assert_eq!(code, Some(0), "{shell}: {err}");
        let script = String::from_utf8(script).unwrap();
        for sub in &subs {
            assert!(
                script.contains(sub.as_str()),
                "{shell} completion lacks `{sub}`"
            );
        }
        assert!(
            script.contains("keep-going"),
            "{shell} completion lacks run's flags"
        );
    }
    let (code, _, err) = common::cli(&["completions", "tcsh"]);
    assert_eq!(code, Some(2), "an unknown shell is a usage error: {err}");
}
