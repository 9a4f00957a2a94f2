//! A matrix of values in [0, 1] as an SVG figure (MAC, AutoMAC).

use super::plot::{err, write_svg, PlotError};
use plotters::prelude::*;
use std::path::Path;

/// A matrix of values in [0, 1] as shaded cells with the value written in each (a MAC
/// matrix): rows top to bottom, columns left to right.
///
/// # Errors
/// [`PlotError`] when the SVG cannot be drawn or written.
pub fn matrix(
    path: &Path,
    title: &str,
    (row_title, rows): (&str, &[String]),
    (column_title, columns): (&str, &[String]),
    values: &[Vec<f64>],
) -> Result<(), PlotError> {
    let cell = 70u32;
    let (w, h) = (
        170 + cell * columns.len().max(1) as u32,
        110 + cell * rows.len().max(1) as u32,
    );
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        draw_matrix(
            &root,
            path,
            title,
            (row_title, rows),
            (column_title, columns),
            values,
        )?;
    }
    write_svg(path, &svg)
}

fn draw_matrix(
    root: &DrawingArea<SVGBackend, plotters::coord::Shift>,
    path: &Path,
    title: &str,
    (row_title, rows): (&str, &[String]),
    (column_title, columns): (&str, &[String]),
    values: &[Vec<f64>],
) -> Result<(), PlotError> {
    let cell = 70u32;
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    root.draw(&Text::new(title.to_string(), (10, 10), ("sans-serif", 18)))
        .map_err(|e| err(path, e))?;
    root.draw(&Text::new(
        column_title.to_string(),
        (160, 40),
        ("sans-serif", 13),
    ))
    .map_err(|e| err(path, e))?;
    root.draw(&Text::new(
        row_title.to_string(),
        (10, 40),
        ("sans-serif", 13),
    ))
    .map_err(|e| err(path, e))?;
    let (x0, y0) = (160i32, 80i32);
    for (j, c) in columns.iter().enumerate() {
        let x = x0 + (j as i32) * cell as i32;
        root.draw(&Text::new(c.clone(), (x + 4, y0 - 18), ("sans-serif", 11)))
            .map_err(|e| err(path, e))?;
    }
    for (i, r) in rows.iter().enumerate() {
        let y = y0 + (i as i32) * cell as i32;
        root.draw(&Text::new(
            r.clone(),
            (10, y + cell as i32 / 2 - 6),
            ("sans-serif", 11),
        ))
        .map_err(|e| err(path, e))?;
        for (j, v) in values
            .get(i)
            .map_or(&[][..], |v| v.as_slice())
            .iter()
            .enumerate()
        {
            let x = x0 + (j as i32) * cell as i32;
            let shade = (255.0 * (1.0 - v.clamp(0.0, 1.0))) as u8;
            let fill = RGBColor(shade, shade, 255);
            root.draw(&Rectangle::new(
                [(x, y), (x + cell as i32, y + cell as i32)],
                fill.filled(),
            ))
            .map_err(|e| err(path, e))?;
            root.draw(&Rectangle::new(
                [(x, y), (x + cell as i32, y + cell as i32)],
                BLACK.stroke_width(1),
            ))
            .map_err(|e| err(path, e))?;
            let ink = if *v > 0.6 { WHITE } else { BLACK };
            root.draw(&Text::new(
                format!("{v:.2}"),
                (x + cell as i32 / 2 - 14, y + cell as i32 / 2 - 7),
                ("sans-serif", 14).into_font().color(&ink),
            ))
            .map_err(|e| err(path, e))?;
        }
    }
    root.present().map_err(|e| err(path, e))?;
    Ok(())
}
