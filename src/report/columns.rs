//! Human names and units for the machine column names of the tables (`measured_hz` →
//! "measured frequency", Hz): the HTML reports show both, the CSV files keep the machine
//! names. Names not listed get their unit from the suffix (`_hz`, `_pct`, `_m`, `_deg`, …).

/// A column's human name, its unit (`None` for labels and flags; "–" for a pure number) and
/// the machine name (`None` where it says nothing more than the human one).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Column {
    /// What a reader calls it.
    pub human: String,
    /// Its unit.
    pub unit: Option<String>,
    /// The CSV/JSON name, shown beside the human one.
    pub machine: Option<String>,
}

/// Names that read differently from their machine form.
const NAMES: &[(&str, &str, Option<&str>)] = &[
    ("mode", "mode", None),
    ("partner", "baseline mode paired", None),
    ("measured_hz", "measured frequency", Some("Hz")),
    ("model_hz", "model frequency", Some("Hz")),
    ("baseline_hz", "baseline frequency", Some("Hz")),
    ("hz", "frequency", Some("Hz")),
    ("spread_hz", "spread", Some("Hz")),
    ("damping_pct", "damping ratio", Some("%")),
    ("damping_change_pct", "damping ratio change", Some("%")),
    ("found_in", "found in recordings", None),
    ("mpc", "modal phase collinearity", Some("–")),
    ("mpd_deg", "mean phase deviation", Some("°")),
    ("frequency_hz", "frequency", Some("Hz")),
    ("point", "point", None),
    ("x_m", "position x", Some("m")),
    ("re", "real part (normalised)", Some("–")),
    ("im", "imaginary part (normalised)", Some("–")),
    (
        "mass_normalised_per_sqrt_kg",
        "mass-normalised shape",
        Some("1/√kg"),
    ),
    ("error_pct", "error", Some("%")),
    ("mac", "MAC", Some("–")),
    ("parameter", "parameter", None),
    ("value", "value", None),
    ("standard_error", "standard error", None),
    ("relative_se_pct", "relative standard error", Some("%")),
    (
        "with_shapes_pct",
        "relative standard error with shapes",
        Some("%"),
    ),
    (
        "frequencies_only_pct",
        "relative standard error, frequencies only",
        Some("%"),
    ),
    ("shift_pct", "shift", Some("%")),
    ("uncertainty_pct", "uncertainty", Some("%")),
    ("significant", "significant", None),
    ("zone", "zone", None),
    ("from_m", "from", Some("m")),
    ("to_m", "to", Some("m")),
    ("k_w_ratio", "k_w ratio to baseline", Some("–")),
    ("k_w_ratio_se", "its standard error", Some("–")),
    ("k_theta_ratio", "k_θ ratio to baseline", Some("–")),
    ("k_theta_ratio_se", "its standard error", Some("–")),
    ("identifiable", "determined by the data", None),
    ("not_told_apart_from", "not told apart from zone", None),
    ("changed", "changed", None),
    ("baseline", "baseline value", None),
    ("ratio", "ratio", Some("–")),
    ("ratio_se", "ratio's standard error", Some("–")),
    ("verdict", "verdict", None),
    ("angle_deg", "angle", Some("°")),
    ("chi2", "χ²", Some("–")),
    ("p_value", "p-value", Some("–")),
    ("direction_dependent", "depends on direction", None),
    ("by_shape", "partner by shape", None),
    ("unit", "unit", None),
    ("start", "start (file's value)", None),
    ("bounds", "bounds", None),
];

/// Units by suffix, longest first.
const SUFFIXES: &[(&str, &str)] = &[
    ("_per_sqrt_kg", "1/√kg"),
    ("_hz", "Hz"),
    ("_pct", "%"),
    ("_deg", "°"),
    ("_rpm", "rpm"),
    ("_kg", "kg"),
    ("_m", "m"),
    ("_s", "s"),
];

/// The human form of a table column.
pub fn column(name: &str) -> Column {
    let machine = |human: &str| (human != name).then(|| name.to_string());
    if let Some((_, human, unit)) = NAMES.iter().find(|(n, _, _)| *n == name) {
        return Column {
            human: (*human).into(),
            unit: unit.map(Into::into),
            machine: machine(human),
        };
    }
    if let Some(point) = name.strip_prefix("phi_") {
        return Column {
            human: format!("shape at {point} (real part)"),
            unit: Some("–".into()),
            machine: Some(name.into()),
        };
    }
    if name.contains(' ') {
        // Already a human heading ("model 1 (163.2 Hz)").
        return Column {
            human: name.into(),
            unit: None,
            machine: None,
        };
    }
    for (suffix, unit) in SUFFIXES {
        if let Some(stem) = name.strip_suffix(suffix) {
            let human = stem.replace('_', " ");
            return Column {
                machine: machine(&human),
                human,
                unit: Some((*unit).into()),
            };
        }
    }
    let human = name.replace('_', " ");
    Column {
        machine: machine(&human),
        human,
        unit: None,
    }
}

/// The unit of a rotor-file number by its path (the file's SI units; lengths in the file's
/// `units.length`): a contact's springs are per metre of contact.
pub fn parameter_unit(path: &str) -> &'static str {
    let last = path.rsplit('.').next().unwrap_or(path);
    let contact = path.contains(".contact");
    match last {
        "youngs_modulus" | "shear_modulus" => "Pa",
        "density" => "kg/m³",
        "k_w" if contact => "N/m²",
        "k_theta" if contact => "N·m/rad per m",
        "k_w" => "N/m",
        "k_theta" => "N·m/rad",
        "poisson_ratio" | "shear_coefficient" => "–",
        "mass" => "kg",
        "length" | "outer_diameter" | "inner_diameter" | "position" => "file length unit",
        _ => "file unit",
    }
}
