//! The figures' defects of issue 32, each checked on the SVG text of a synthetic figure drawn
//! by the one axis/legend helper (`report::plot`): legends under the data, integer mode axes
//! with markers and no joining lines, no "-0.0" or "60.0" ticks, the last tick inside the
//! picture, no legend entry for an empty class. The browser check
//! (`scripts/browser-check.sh`) measures the same on the rendered reports.

use rotormodal::report::plot::{self, ModeSeries, Series};

fn svg_of(draw: impl FnOnce(&std::path::Path)) -> String {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("f.svg");
    draw(&p);
    std::fs::read_to_string(p).unwrap()
}

/// The text of every `<text>` element.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// A numeric attribute of the first element starting with `tag`.
fn attr(svg: &str, tag: &str, name: &str) -> f64 {
    let at = svg.find(tag).unwrap_or_else(|| panic!("no {tag}"));
    let rest = &svg[at..];
    let key = format!(" {name}=\"");
    let v = &rest[rest.find(&key).unwrap() + key.len()..];
    v[..v.find('"').unwrap()].parse().unwrap()
}

#[test]
fn tick_labels_carry_the_decimals_their_values_need_and_zero_has_no_sign() {
    assert_eq!(plot::tick(-1e-12, 2.0), "0");
    assert_eq!(plot::tick(-0.0, 2.0), "0");
    assert_eq!(plot::tick(60.0, 1000.0), "60");
    assert_eq!(plot::tick(1000.0, 1000.0), "1000");
    assert_eq!(plot::tick(0.25, 1.0), "0.25");
    assert_eq!(plot::tick(-0.4, 2.0), "-0.4");
    assert_eq!(plot::tick(2.5e9, 1e10), "2.5e9");
}

#[test]
fn a_mode_axis_has_integer_ticks_and_markers_without_joining_lines() {
    let a = [
        (1, 103.1, None),
        (2, 173.4, None),
        (3, 232.8, None),
        (4, 389.1, None),
        (5, 610.9, None),
    ];
    let b = [
        (1, 112.2, Some(3.0)),
        (2, 169.0, Some(3.0)),
        (3, 217.5, Some(3.0)),
        (4, 388.3, Some(3.0)),
        (5, 604.4, Some(3.0)),
    ];
    let svg = svg_of(|p| {
        plot::modes(
            p,
            "t",
            ("model mode", "frequency (Hz)"),
            &[
                ModeSeries {
                    label: "measured".into(),
                    points: &a,
                },
                ModeSeries {
                    label: "model".into(),
                    points: &b,
                },
            ],
        )
        .unwrap()
    });
    let t = texts(&svg);
    for n in ["1", "2", "3", "4", "5"] {
        assert!(t.iter().any(|x| x == n), "tick {n} missing: {t:?}");
    }
    assert!(
        !t.iter().any(|x| x.ends_with(".5") || x == "1.0"),
        "fractional mode ticks: {t:?}"
    );
    // 10 data markers and 2 legend dots; no line series (only the axes' own lines).
    assert_eq!(svg.matches("<circle").count(), 12);
    assert!(t.iter().any(|x| x == "measured") && t.iter().any(|x| x == "model"));
}

#[test]
fn the_legend_lies_under_the_plotting_area_not_over_the_data() {
    let pts: Vec<(f64, f64)> = (0..=100)
        .map(|i| (10.0 * i as f64, (i as f64 / 7.0).sin()))
        .collect();
    let svg = svg_of(|p| {
        let s = [Series {
            label: "a curve whose legend would cover it".into(),
            points: &pts,
            dashed: false,
        }];
        plot::lines(
            p,
            "t",
            "frequency (Hz)",
            "y",
            &s,
            &[(500.0, "500.0".into())],
        )
        .unwrap()
    });
    let bottom = attr(&svg, "<rect class=\"plot-area\"", "y")
        + attr(&svg, "<rect class=\"plot-area\"", "height");
    let legend = &svg[svg.find("<g class=\"legend\"").expect("a legend group")..];
    let y = attr(legend, "<text", "y");
    assert!(
        y > bottom + 20.0,
        "legend text at y = {y}, plotting area ends at {bottom}"
    );
    // The last x tick fits inside the picture: its centre at least half its width (0.6 em
    // a character at 12 px) from the right edge.
    let width = attr(&svg, "<svg", "width");
    let (label, x) = svg
        .split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = t[t.find('>')? + 1..t.find("</text>")?].trim().to_string();
            let y = attr(t, "", "y");
            (body.parse::<f64>().is_ok() && y > bottom).then(|| (body, attr(t, "", "x")))
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .expect("x ticks");
    let half = 0.5 * 0.6 * 12.0 * label.chars().count() as f64;
    assert!(
        x + half <= width,
        "tick {label} at x = {x} in a {width} px picture"
    );
    assert!(
        !texts(&svg)
            .iter()
            .any(|t| t == "1000.0" || t == "-0" || t == "-0.0"),
        "{:?}",
        texts(&svg)
    );
}

#[test]
fn mode_shape_panels_have_no_signed_zero_few_y_ticks_and_whole_end_dots() {
    let w: Vec<(f64, f64)> = (0..=50)
        .map(|i| {
            (
                3.12 * i as f64 / 50.0,
                (std::f64::consts::PI * i as f64 / 50.0).cos(),
            )
        })
        .collect();
    let svg = svg_of(|p| {
        let panels = vec![(
            "mode 1".to_string(),
            vec![Series {
                label: "shaft".into(),
                points: &w,
                dashed: false,
            }],
            vec![(0.0, 1.0, "A".to_string()), (3.12, -1.0, "C".to_string())],
        )];
        plot::panels_marked(p, "shapes", ("x (m)", "W (normalised)"), &panels).unwrap()
    });
    let t = texts(&svg);
    assert!(!t.iter().any(|x| x == "-0" || x == "-0.0"), "{t:?}");
    // At most 5 y ticks beside ~8 x ticks in a 210 px panel.
    let numbers = t.iter().filter(|x| x.parse::<f64>().is_ok()).count();
    assert!(numbers <= 16, "crowded ticks: {t:?}");
    // The dot at x = 0 lies inside the plotting area with its 5 px radius.
    let left = attr(&svg, "<rect class=\"plot-area\"", "x");
    let cx = attr(&svg, "<circle", "cx");
    assert!(cx - 5.0 >= left, "end dot at {cx}, area from {left}");
    assert!(t.iter().any(|x| x == "measured at the points"));
}

#[test]
fn an_empty_pole_class_gets_no_legend_entry() {
    let stable = [(100.0, 10.0), (100.2, 12.0)];
    let svg = svg_of(|p| {
        plot::stabilization(
            p,
            "s",
            &[("new", 3, Vec::new()), ("stable", 2, stable.to_vec())],
            &[(0.0, 1.0), (1000.0, 2.0)],
            &[100.1],
            (0.0, 1000.0, 20.0),
        )
        .unwrap()
    });
    let t = texts(&svg);
    assert!(t.iter().any(|x| x == "stable"));
    assert!(!t.iter().any(|x| x == "new"), "{t:?}");
}
