use crate::model::{ModelError, RotorSpec};
use crate::setting::Setting;

/// A free parameter: a dotted path into the rotor file and its bounds (in the file's units).
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Its dotted path in the rotor file.
    pub path: String,
    /// Lower bound, in the file's units (> 0: the search is in log space).
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
}

/// Physically sensible default bounds for the kind of quantity a path names, around its
/// current value `v` where the kind has no natural range.
pub fn default_bounds(path: &str, v: f64) -> (f64, f64) {
    let last = path.rsplit('.').next().unwrap_or(path);
    match last {
        "youngs_modulus" => (1e9, 5e11),
        "density" => (500.0, 20000.0),
        "k_w" => (1e3, 1e13),
        "k_theta" => (1e2, 1e12),
        "shear_coefficient" => (0.3, 1.2),
        "poisson_ratio" => (0.01, 0.49),
        _ if v > 0.0 => (0.5 * v, 2.0 * v),
        _ => (1e-6, 1.0),
    }
}

impl Parameter {
    /// The parameter at `path` with `bounds` or the default ones; checks the path exists.
    ///
    /// # Errors
    /// [`ModelError::BadParameter`] when `path` names no number of `spec`;
    /// [`ModelError::BadSetting`] for bounds that are not 0 < lower < upper.
    pub fn new(
        spec: &mut RotorSpec,
        path: &str,
        bounds: Option<(f64, f64)>,
    ) -> Result<Parameter, ModelError> {
        // Named as what it is here, a free parameter (`--free`, `identify.free`), not a `--set`.
        let v = spec
            .get(path)
            .map_err(|e| match e {
                ModelError::BadSet { path, message } => ModelError::BadParameter { path, message },
                other => other,
            })?
            .unwrap_or(0.0);
        let (lower, upper) = bounds.unwrap_or_else(|| default_bounds(path, v));
        if !(lower > 0.0 && upper > lower && upper.is_finite()) {
            return Err(ModelError::setting(
                Setting::Bounds,
                format!(" {path}"),
                "0 < LO < HI (the search is in log space)",
                format!("{lower}:{upper}"),
            ));
        }
        Ok(Parameter {
            path: path.to_string(),
            lower,
            upper,
        })
    }

    /// The start inside the bounds: the file's value if positive, else the geometric middle.
    pub fn start(&self, spec: &mut RotorSpec) -> f64 {
        let v = spec.get(&self.path).ok().flatten().unwrap_or(0.0);
        if v > 0.0 {
            v.clamp(self.lower, self.upper)
        } else {
            (self.lower * self.upper).sqrt()
        }
    }
}
