/// The condition at one end of the shaft or of a sleeve (paper eq. 25-26).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EndCondition {
    /// No moment, no shear force.
    Free,
    /// Deflection held, rotation free.
    Pinned,
    /// Deflection and rotation held.
    Clamped,
    /// Point springs to ground: `k_w` in N/m on the deflection, `k_theta` in N m/rad on the
    /// rotation.
    Springs {
        /// Translational stiffness, N/m.
        k_w: f64,
        /// Rotational stiffness, N m/rad.
        k_theta: f64,
    },
}

impl EndCondition {
    /// Whether the deflection / rotation dof is removed (held at zero).
    pub(crate) fn holds(&self) -> (bool, bool) {
        match self {
            EndCondition::Free | EndCondition::Springs { .. } => (false, false),
            EndCondition::Pinned => (true, false),
            EndCondition::Clamped => (true, true),
        }
    }

    /// Spring stiffnesses (zero when the end is not a spring end).
    pub(crate) fn springs(&self) -> (f64, f64) {
        match *self {
            EndCondition::Springs { k_w, k_theta } => (k_w, k_theta),
            _ => (0.0, 0.0),
        }
    }
}

impl std::fmt::Display for EndCondition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            EndCondition::Free => write!(f, "free"),
            EndCondition::Pinned => write!(f, "pinned"),
            EndCondition::Clamped => write!(f, "clamped"),
            EndCondition::Springs { k_w, k_theta } => {
                write!(
                    f,
                    "springs k_w = {k_w:e} N/m, k_theta = {k_theta:e} N m/rad"
                )
            }
        }
    }
}
