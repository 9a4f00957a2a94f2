//! The examples of the README and of every page in docs/ are the commands' output: every
//! `$ rotormodal …` block is run and its printed lines compared (a line `...` stands for any
//! lines, a line ending in `...` for any ending), so no figure in a tour can drift from what
//! the program prints.
mod common;

struct Example {
    file: String,
    line: usize,
    args: Vec<String>,
    expected: Vec<String>,
}

/// README.md and every docs/*.md, in name order.
fn documents() -> Vec<String> {
    let mut docs: Vec<String> = std::fs::read_dir(common::repo("docs"))
        .map(|d| {
            d.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".md"))
                .map(|n| format!("docs/{n}"))
                .collect()
        })
        .unwrap_or_default();
    docs.sort();
    docs.insert(0, "README.md".to_string());
    docs
}

fn examples(file: &str) -> Vec<Example> {
    let text = std::fs::read_to_string(common::repo(file)).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if let Some(cmd) = lines[i].strip_prefix("$ rotormodal ") {
            let line = i + 1;
            let mut cmd = cmd.to_string();
            while cmd.ends_with('\\') {
                cmd.pop();
                i += 1;
                cmd.push(' ');
                cmd.push_str(lines[i].trim());
            }
            i += 1;
            let mut expected = Vec::new();
            while i < lines.len() && !lines[i].starts_with("$ ") && !lines[i].starts_with("```") {
                expected.push(lines[i].trim_end().to_string());
                i += 1;
            }
            while expected.last().is_some_and(|l| l.is_empty()) {
                expected.pop();
            }
            out.push(Example {
                file: file.to_string(),
                line,
                args: cmd.split_whitespace().map(str::to_string).collect(),
                expected,
            });
        } else {
            i += 1;
        }
    }
    out
}

/// Whether `actual` matches `expected` with `...` wildcards.
fn matches(expected: &[String], actual: &[String]) -> Result<(), String> {
    let mut a = 0;
    let mut free = false;
    for e in expected {
        if e.trim() == "..." {
            free = true;
            continue;
        }
        let ok = |x: &String| match e.strip_suffix("...") {
            Some(prefix) => x.starts_with(prefix),
            None => x == e,
        };
        if free {
            match actual[a..].iter().position(ok) {
                Some(k) => a += k + 1,
                None => return Err(format!("`{e}` not found")),
            }
        } else {
            match actual.get(a) {
                Some(x) if ok(x) => a += 1,
                Some(x) => return Err(format!("expected `{e}`, printed `{x}`")),
                None => return Err(format!("expected `{e}`, the output ended")),
            }
        }
        free = false;
    }
    if !free && a != actual.len() {
        return Err(format!("the output goes on: `{}`", actual[a]));
    }
    Ok(())
}

#[test]
fn every_example_of_the_readme_and_docs_prints_what_they_say() {
    let mut checked = 0;
    let mut in_readme = 0;
    for ex in documents().iter().flat_map(|d| examples(d)) {
        if ex.expected.is_empty() {
            continue; // a command shown without its output
        }
        let out = assert_cmd::Command::cargo_bin("rotormodal")
            .unwrap()
            .args(&ex.args)
            .current_dir(common::repo(""))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{} line {}: {}",
            ex.file,
            ex.line,
            String::from_utf8_lossy(&out.stderr)
        );
        let actual: Vec<String> = String::from_utf8_lossy(&out.stdout)
            .lines()
            .map(|l| l.trim_end().to_string())
            .collect();
        let mut actual = actual;
        while actual.last().is_some_and(|l| l.is_empty()) {
            actual.pop();
        }
        if let Err(e) = matches(&ex.expected, &actual) {
            panic!(
                "{} line {} (`rotormodal {}`): {e}\n--- printed ---\n{}",
                ex.file,
                ex.line,
                ex.args.join(" "),
                actual.join("\n")
            );
        }
        checked += 1;
        in_readme += usize::from(ex.file == "README.md");
    }
    assert!(checked >= 10, "only {checked} examples found");
    assert!(in_readme >= 2, "only {in_readme} README examples found");
}
