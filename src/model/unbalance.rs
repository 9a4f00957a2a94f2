//! The forced response of the spinning rotor to a mass unbalance: at each running speed Ω
//! the exact dynamic stiffness of forward whirl at ω = Ω, damping included, solved for the
//! synchronous force, K_Ω(Ω) W = U Ω² e^{iβ} at the unbalance's node (W = W_x + iW_y, the
//! complex whirl coordinate of `exact`; the unbalance force rotates with the shaft, so it
//! excites forward whirl only on isotropic supports).

use super::error::ModelError;
use super::exact::{ExactSolver, Mesh, Whirl};
use super::rotor::Rotor;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// A mass unbalance on the shaft.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unbalance {
    /// Position on the shaft, m from its left end (a station or a section end).
    pub position_m: f64,
    /// Mass × eccentricity, kg m.
    pub amount_kg_m: f64,
    /// Angle of the heavy spot after the keyphasor mark, against the rotation, degrees.
    pub angle_deg: f64,
}

/// The synchronous response W(Ω) = W_x + iW_y, m, at each of `positions_m` (each a node of
/// the rotor: a station or a section end) for each of `speeds_rad_s` (rows: speeds).
/// The motion is Re(W e^{iΩt}) in x and Im(W e^{iΩt}) in y; the heavy spot is at
/// angle β = −`angle_deg` at t = 0.
///
/// # Errors
/// [`ModelError::Invalid`] for a position that is not a node, a negative speed or an
/// unbalance that is not finite; [`ModelError::Numerical`] for a singular dynamic stiffness
/// (an undamped rotor exactly at a critical speed).
pub fn unbalance_response(
    rotor: &Rotor,
    unbalance: &Unbalance,
    positions_m: &[f64],
    speeds_rad_s: &[f64],
) -> Result<Vec<Vec<Complex64>>, ModelError> {
    if !(unbalance.amount_kg_m.is_finite() && unbalance.angle_deg.is_finite()) {
        return Err(ModelError::invalid(
            "unbalance",
            "a finite amount (kg m) and angle (degrees)",
            format!("{} kg m at {}°", unbalance.amount_kg_m, unbalance.angle_deg),
        ));
    }
    speeds_rad_s
        .iter()
        .map(|&w| response_at(rotor, unbalance, positions_m, w))
        .collect()
}

/// The shaft translation dof at `x_m` of `mesh`, `None` where the shaft is held there.
fn node_dof(mesh: &Mesh, x_m: f64, what: &str) -> Result<Option<usize>, ModelError> {
    mesh.nodes
        .iter()
        .find(|n| (n.x_m - x_m).abs() <= 1e-9 * (1.0 + x_m.abs()))
        .map(|n| n.shaft[0])
        .ok_or_else(|| {
            let mut at: Vec<String> = mesh.nodes.iter().map(|n| position_text(n.x_m)).collect();
            at.dedup();
            ModelError::invalid(
                what,
                format!(
                    "a node of the rotor (a station or a section end), m: {}",
                    at.join(", ")
                ),
                format!("{x_m} m"),
            )
        })
}

/// `x_m` with the fewest decimals (at least 4) that read back as the same node: within the
/// tolerance the node lookup matches positions by (1e-9 relative).
pub fn position_text(x_m: f64) -> String {
    (4..=15)
        .map(|d| format!("{x_m:.d$}"))
        .find(|t| {
            t.parse::<f64>()
                .is_ok_and(|v| (v - x_m).abs() <= 1e-9 * (1.0 + x_m.abs()))
        })
        .unwrap_or_else(|| format!("{x_m}"))
}

fn response_at(
    rotor: &Rotor,
    unbalance: &Unbalance,
    positions_m: &[f64],
    speed_rad_s: f64,
) -> Result<Vec<Complex64>, ModelError> {
    let solver = ExactSolver::spinning(rotor, speed_rad_s, Whirl::Forward)?;
    // Only the layout's nodes are wanted: a plan at the running speed places them all.
    let mesh = solver.mesh(speed_rad_s.max(1.0) * 1.5);
    let force_dof = node_dof(&mesh, unbalance.position_m, "unbalance position")?;
    let dofs = positions_m
        .iter()
        .map(|&x| node_dof(&mesh, x, "response position"))
        .collect::<Result<Vec<_>, _>>()?;
    let Some(f) = force_dof else {
        return Ok(vec![Complex64::new(0.0, 0.0); positions_m.len()]);
    };
    if speed_rad_s == 0.0 {
        return Ok(vec![Complex64::new(0.0, 0.0); positions_m.len()]);
    }
    let k = solver
        .stiffness_damped(&mesh, Complex64::new(speed_rad_s, 0.0), 1.0)?
        .to_dense();
    let mut rhs = DVector::<Complex64>::zeros(mesh.ndof);
    rhs[f] = Complex64::from_polar(
        unbalance.amount_kg_m * speed_rad_s * speed_rad_s,
        -unbalance.angle_deg.to_radians(),
    );
    let x = solve(k, rhs).ok_or_else(|| {
        ModelError::Numerical(format!(
            "the dynamic stiffness is singular at {:.3} rpm (an undamped rotor at a critical speed: give the supports damping, c_w)",
            speed_rad_s * 30.0 / std::f64::consts::PI
        ))
    })?;
    Ok(dofs
        .iter()
        .map(|d| d.map_or(Complex64::new(0.0, 0.0), |i| x[i]))
        .collect())
}

fn solve(k: DMatrix<Complex64>, rhs: DVector<Complex64>) -> Option<DVector<Complex64>> {
    let x = k.lu().solve(&rhs)?;
    x.iter()
        .all(|v| v.re.is_finite() && v.im.is_finite())
        .then_some(x)
}

/// The speed (rad/s) of the peak of the unbalance response's amplitude |W| at `position_m`
/// nearest `guess_rad_s` — what a run-up measures as a critical speed at a probe there, and
/// not the same as the crossing of the damped whirl frequency with the order line: the other
/// modes' shares at the probe move the peak (by up to 0.1 % on the exciter). A grid of 17
/// speeds over ± `half_width` × `guess_rad_s` brackets the largest amplitude, which a
/// golden-section search then places to 1e-10 of the guess (at most 60 steps). `None` when
/// the largest amplitude on the grid is at its edge (no peak inside). With `derivatives` n
/// = 1 or 2 the amplitude is that of a velocity or an acceleration, Ωⁿ|W| (what a velocity
/// pickup or an accelerometer peaks at: above the displacement's peak).
///
/// # Errors
/// As [`unbalance_response`].
pub fn response_peak(
    rotor: &Rotor,
    (unbalance_m, position_m): (f64, f64),
    derivatives: u32,
    guess_rad_s: f64,
    half_width: f64,
) -> Result<Option<f64>, ModelError> {
    let unit = Unbalance {
        position_m: unbalance_m,
        amount_kg_m: 1.0,
        angle_deg: 0.0,
    };
    let amp = |w: f64| -> Result<f64, ModelError> {
        Ok(response_at(rotor, &unit, &[position_m], w)?[0].norm() * w.powi(derivatives as i32))
    };
    let n = 17;
    let grid: Vec<f64> = (0..n)
        .map(|k| guess_rad_s * (1.0 - half_width + 2.0 * half_width * k as f64 / (n - 1) as f64))
        .collect();
    let a = grid
        .iter()
        .map(|&w| amp(w))
        .collect::<Result<Vec<_>, _>>()?;
    let top = (0..n).max_by(|&i, &j| a[i].total_cmp(&a[j])).unwrap_or(0);
    if top == 0 || top == n - 1 {
        return Ok(None);
    }
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut lo, mut hi) = (grid[top - 1], grid[top + 1]);
    let (mut c, mut d) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut fc, mut fd) = (amp(c)?, amp(d)?);
    for _ in 0..60 {
        if hi - lo < 1e-10 * guess_rad_s {
            break;
        }
        if fc > fd {
            (hi, d, fd) = (d, c, fc);
            c = hi - g * (hi - lo);
            fc = amp(c)?;
        } else {
            (lo, c, fc) = (c, d, fd);
            d = lo + g * (hi - lo);
            fd = amp(d)?;
        }
    }
    Ok(Some(0.5 * (lo + hi)))
}

#[cfg(test)]
mod tests {
    use super::position_text;

    #[test]
    fn a_printed_position_reads_back_as_the_same_node() {
        for x in [
            0.0,
            2.2105,
            1.3032,
            1.75683333333333,
            5.27 / 3.0,
            12.345678901234,
        ] {
            let t = position_text(x);
            let v: f64 = t.parse().unwrap();
            assert!((v - x).abs() <= 1e-9 * (1.0 + x), "{x} printed {t}");
        }
        assert_eq!(position_text(2.2105), "2.2105");
    }
}
