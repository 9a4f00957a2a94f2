//! Meshing a rotor into Timoshenko elements, with element boundaries at every section end,
//! sleeve end and station, and the global dof numbering.

use crate::model::boundary::EndCondition;
use crate::model::error::ModelError;
use crate::model::rotor::{Body, Rotor};
use crate::model::section::BeamProperties;
use crate::setting::Setting;

/// Mesh options.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FeOptions {
    /// Longest element, m; `None` for the default, the shorter of 5 mm and 1/400 of the shaft:
    /// the first 10 modes of both shipped models within 0.01 % of the exact solution (measured
    /// 0.0059 % on the Table 4 rotor, 0.0016 % on the exciter; `tests/fe_cross_check.rs`), and
    /// small rotors meshed as finely relative to their size.
    pub element_length_m: Option<f64>,
}

impl FeOptions {
    /// Elements of at most `element_length_m`.
    pub fn with_element_length(element_length_m: f64) -> FeOptions {
        FeOptions {
            element_length_m: Some(element_length_m),
        }
    }

    /// The element length used for `rotor`.
    pub fn element_length_for(&self, rotor: &Rotor) -> f64 {
        self.element_length_m
            .unwrap_or_else(|| (rotor.length_m() / 400.0).min(0.005))
    }
}

#[derive(Debug, Clone)]
pub(crate) struct FeElement {
    pub length_m: f64,
    pub props: BeamProperties,
    /// [w1, θ1, w2, θ2] global dofs (None where held).
    pub dofs: [Option<usize>; 4],
    /// For a sleeve element: the coincident shaft element and the contact stiffnesses.
    pub contact: Option<(usize, f64, f64)>,
}

/// The FE model: elements, nodal springs and masses, dof count.
#[derive(Debug, Clone)]
pub struct FeMesh {
    pub(crate) elements: Vec<FeElement>,
    /// (dof, stiffness, mass) added on the diagonal.
    pub(crate) point: Vec<(usize, f64, f64)>,
    /// (rotation dof, polar inertia of a disk, kg m²): the gyroscopic term at speed.
    pub(crate) polar: Vec<(usize, f64)>,
    /// (dof, viscous damping of a support): N s/m on deflection, N m s/rad on rotation.
    pub(crate) damping: Vec<(usize, f64)>,
    pub(crate) ndof: usize,
}

impl FeMesh {
    /// Degrees of freedom (2 per node of every body).
    pub fn ndof(&self) -> usize {
        self.ndof
    }
    /// Number of elements.
    pub fn elements(&self) -> usize {
        self.elements.len()
    }

    /// Meshes `rotor` into elements no longer than `options` allows.
    ///
    /// # Errors
    /// [`ModelError::BadSetting`] for an element length that is not positive or gives more
    /// than 200 000 elements.
    pub fn new(rotor: &Rotor, options: FeOptions) -> Result<FeMesh, ModelError> {
        let h = options.element_length_for(rotor);
        if !(h > 0.0 && h.is_finite()) {
            return Err(ModelError::setting(
                Setting::ElementLength,
                "",
                "a positive length in m",
                h,
            ));
        }
        let length = rotor.length_m();
        if length / h > 2.0e5 {
            return Err(ModelError::setting(
                Setting::ElementLength,
                "",
                format!(
                    "at least {:.3e} m (at most 200000 elements)",
                    length / 2.0e5
                ),
                h,
            ));
        }
        let tol = 1e-9 * length;
        let mut cuts = vec![0.0, length];
        let mut x = 0.0;
        for s in &rotor.shaft.sections {
            x += s.length_m;
            cuts.push(x);
        }
        for sl in &rotor.sleeves {
            let mut x = sl.start_m;
            cuts.push(x);
            for s in &sl.body.sections {
                x += s.length_m;
                cuts.push(x);
            }
            cuts.extend(sl.contact_cuts());
        }
        cuts.extend(rotor.stations.iter().map(|s| s.position_m));
        cuts.sort_by(f64::total_cmp);
        let mut xs: Vec<f64> = Vec::new();
        for c in cuts {
            if xs.last().is_none_or(|&l| c - l > tol) {
                xs.push(c.min(length));
            }
        }
        // Nodes: every cut, and equal subdivisions between cuts.
        let mut nodes = vec![0.0];
        for w in xs.windows(2) {
            let n = ((w[1] - w[0]) / h).ceil().max(1.0) as usize;
            for k in 1..=n {
                nodes.push(w[0] + (w[1] - w[0]) * k as f64 / n as f64);
            }
        }
        let near = |x: f64| -> usize {
            nodes
                .iter()
                .enumerate()
                .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
                .map(|(i, _)| i)
                .unwrap_or(0)
        };
        let last = nodes.len() - 1;
        let spans: Vec<(usize, usize)> = rotor
            .sleeves
            .iter()
            .map(|sl| (near(sl.start_m), near(sl.end_m())))
            .collect();
        let holds = |e: &EndCondition| match e {
            EndCondition::Pinned => (true, false),
            EndCondition::Clamped => (true, true),
            _ => (false, false),
        };
        // Dofs numbered node by node (shaft, then the sleeves there) to keep K and M banded.
        let mut ndof = 0;
        let mut take = |held: bool| {
            if held {
                None
            } else {
                ndof += 1;
                Some(ndof - 1)
            }
        };
        let mut shaft_dofs: Vec<[Option<usize>; 2]> = Vec::with_capacity(nodes.len());
        let mut sleeve_dofs: Vec<Vec<[Option<usize>; 2]>> = vec![Vec::new(); rotor.sleeves.len()];
        for i in 0..nodes.len() {
            let (hw, ht) = if i == 0 {
                holds(&rotor.shaft.left)
            } else if i == last {
                holds(&rotor.shaft.right)
            } else {
                (false, false)
            };
            shaft_dofs.push([take(hw), take(ht)]);
            for (s, &(a, b)) in spans.iter().enumerate() {
                if i >= a && i <= b {
                    let body = &rotor.sleeves[s].body;
                    let (hw, ht) = if i == a {
                        holds(&body.left)
                    } else if i == b {
                        holds(&body.right)
                    } else {
                        (false, false)
                    };
                    sleeve_dofs[s].push([take(hw), take(ht)]);
                }
            }
        }
        let mut elements = Vec::new();
        let mut point = Vec::new();
        let mut polar = Vec::new();
        let mut damping = Vec::new();
        let props_at = |body: &Body, x_local: f64| -> BeamProperties {
            let mut end = 0.0;
            for s in &body.sections {
                end += s.length_m;
                if x_local < end {
                    return rotor.properties(s);
                }
            }
            rotor.properties(body.sections.last().expect("validated body"))
        };
        for i in 0..last {
            let mid = 0.5 * (nodes[i] + nodes[i + 1]);
            let (a, b) = (shaft_dofs[i], shaft_dofs[i + 1]);
            elements.push(FeElement {
                length_m: nodes[i + 1] - nodes[i],
                props: props_at(&rotor.shaft, mid),
                dofs: [a[0], a[1], b[0], b[1]],
                contact: None,
            });
        }
        let springs = |e: &EndCondition| match *e {
            EndCondition::Springs { k_w, k_theta } => (k_w, k_theta),
            _ => (0.0, 0.0),
        };
        let add_springs =
            |point: &mut Vec<(usize, f64, f64)>, d: [Option<usize>; 2], e: &EndCondition| {
                let (kw, kt) = springs(e);
                if let Some(i) = d[0] {
                    point.push((i, kw, 0.0));
                }
                if let Some(i) = d[1] {
                    point.push((i, kt, 0.0));
                }
            };
        add_springs(&mut point, shaft_dofs[0], &rotor.shaft.left);
        add_springs(&mut point, shaft_dofs[last], &rotor.shaft.right);
        for st in &rotor.stations {
            let d = shaft_dofs[near(st.position_m)];
            if let Some(i) = d[0] {
                point.push((i, st.k_w, st.mass_kg));
                if st.c_w > 0.0 {
                    damping.push((i, st.c_w));
                }
            }
            if let Some(i) = d[1] {
                point.push((i, st.k_theta, st.diametral_inertia_kg_m2));
                if st.polar_inertia_kg_m2 > 0.0 {
                    polar.push((i, st.polar_inertia_kg_m2));
                }
                if st.c_theta > 0.0 {
                    damping.push((i, st.c_theta));
                }
            }
        }
        for (s, sl) in rotor.sleeves.iter().enumerate() {
            let (a, b) = spans[s];
            let dofs = &sleeve_dofs[s];
            add_springs(&mut point, dofs[0], &sl.body.left);
            add_springs(&mut point, dofs[b - a], &sl.body.right);
            for i in a..b {
                let mid = 0.5 * (nodes[i] + nodes[i + 1]);
                let (p, q) = (dofs[i - a], dofs[i + 1 - a]);
                let c = sl.contact_at(mid);
                elements.push(FeElement {
                    length_m: nodes[i + 1] - nodes[i],
                    props: props_at(&sl.body, mid - sl.start_m),
                    dofs: [p[0], p[1], q[0], q[1]],
                    contact: Some((i, c.k_w, c.k_theta)),
                });
            }
        }
        Ok(FeMesh {
            elements,
            point,
            polar,
            damping,
            ndof,
        })
    }
}
