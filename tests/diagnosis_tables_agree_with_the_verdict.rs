//! `diagnose`'s text and Markdown tables are the page's: the zone table says whether the data
//! determine each zone and which zones it cannot be told apart from (the verdict's pairs,
//! one table function for every format), never the old `separable: yes` beside a verdict
//! that says otherwise; the parameter table states each parameter's unit.
mod common;

#[test]
fn the_text_and_markdown_zone_and_parameter_tables_carry_the_pages_columns_and_units() {
    for format in ["text", "markdown"] {
        let (code, out, err) = common::cli(&[
            "diagnose",
            "recordings/exciter/test.toml",
            "recordings/exciter-loosened/test.toml",
            "--locate",
            "sleeves.armature.contact",
            "--format",
            format,
            "--quiet",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let text = String::from_utf8(out).unwrap();
        assert!(!text.contains("separable"), "{format}: {text}");
        let header = text
            .lines()
            .find(|l| l.contains("k_w_ratio_se"))
            .expect("a zone table");
        assert!(
            header.contains("identifiable") && header.contains("not_told_apart_from"),
            "{format}: {header}"
        );
        // Zone 2 (the third, the loosened one) with its ordinal.
        assert!(text.contains("2 (3rd of 5)"), "{format}: {text}");
        let params = text
            .lines()
            .find(|l| l.contains("ratio_se") && l.contains("baseline"))
            .expect("a parameter table");
        assert!(params.contains("unit"), "{format}: {params}");
        assert!(
            text.contains("kg/m³") && text.contains("N/m²"),
            "{format}: {text}"
        );
    }
}
