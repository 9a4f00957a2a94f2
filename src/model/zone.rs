//! Cutting a rotor into zones: the stretches between section ends, sleeve ends and stations,
//! in each of which the field equations have constant coefficients (4 fields where the shaft
//! is alone, 8 where a sleeve rides on it).

use super::boundary::EndCondition;
use super::rotor::{Contact, Rotor};
use super::section::BeamProperties;

/// One beam's coefficients inside a zone, with the section it comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZoneBeam {
    /// The beam's coefficients.
    pub props: BeamProperties,
    /// Index of the section within its body.
    pub section: usize,
}

/// A stretch `[x0_m, x1_m]` of constant coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct Zone {
    /// Left end on the shaft, m.
    pub x0_m: f64,
    /// Right end on the shaft, m.
    pub x1_m: f64,
    /// The shaft's beam here.
    pub shaft: ZoneBeam,
    /// The sleeve riding on the shaft here: its index, coefficients and contact springs.
    pub sleeve: Option<(usize, ZoneBeam, Contact)>,
}

impl Zone {
    /// Length, m.
    pub fn length_m(&self) -> f64 {
        self.x1_m - self.x0_m
    }
}

/// What acts at one point of one body: springs to ground, a rigid mass, held dofs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct PointTerms {
    pub k_w: f64,
    pub k_theta: f64,
    pub mass: f64,
    pub inertia: f64,
    /// Polar moment of inertia of a disk, kg m² (gyroscopic term at speed).
    pub polar: f64,
    /// Support damping, N s/m and N m s/rad.
    pub c_w: f64,
    pub c_theta: f64,
    pub hold_w: bool,
    pub hold_theta: bool,
}

impl PointTerms {
    fn add_end(&mut self, e: &EndCondition) {
        let (hw, ht) = e.holds();
        let (kw, kt) = e.springs();
        self.hold_w |= hw;
        self.hold_theta |= ht;
        self.k_w += kw;
        self.k_theta += kt;
    }
}

/// A zone boundary. Shaft terms always; one entry per sleeve that has material here.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Node {
    pub x_m: f64,
    pub shaft: PointTerms,
    pub sleeves: Vec<(usize, PointTerms)>,
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Layout {
    pub zones: Vec<Zone>,
    /// `zones.len() + 1` nodes, node i at the left of zone i.
    pub nodes: Vec<Node>,
}

impl Layout {
    pub fn new(rotor: &Rotor) -> Layout {
        let length = rotor.length_m();
        let tol = 1e-9 * length;
        let mut cuts: Vec<f64> = rotor.shaft.boundaries();
        for s in &rotor.sleeves {
            cuts.extend(s.body.boundaries().iter().map(|b| s.start_m + b));
            cuts.extend(s.contact_cuts());
        }
        cuts.extend(rotor.stations.iter().map(|s| s.position_m));
        cuts.sort_by(f64::total_cmp);
        let mut xs: Vec<f64> = Vec::new();
        for c in cuts {
            let c = c.clamp(0.0, length);
            match xs.last() {
                Some(&last) if c - last <= tol => {}
                _ => xs.push(c),
            }
        }
        // The last cut is the shaft end exactly.
        if let Some(last) = xs.last_mut() {
            *last = length;
        }
        let nearest = |x: f64| -> usize {
            xs.iter()
                .enumerate()
                .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
                .map(|(i, _)| i)
                .unwrap_or(0)
        };
        let mut zones = Vec::with_capacity(xs.len() - 1);
        for w in xs.windows(2) {
            let mid = 0.5 * (w[0] + w[1]);
            let shaft_section = section_index(&rotor.shaft.boundaries(), mid);
            let shaft = ZoneBeam {
                props: rotor.properties(&rotor.shaft.sections[shaft_section]),
                section: shaft_section,
            };
            let sleeve = rotor.sleeves.iter().enumerate().find_map(|(i, s)| {
                (mid > s.start_m && mid < s.end_m()).then(|| {
                    let k = section_index(&s.body.boundaries(), mid - s.start_m);
                    (
                        i,
                        ZoneBeam {
                            props: rotor.properties(&s.body.sections[k]),
                            section: k,
                        },
                        s.contact_at(mid),
                    )
                })
            });
            zones.push(Zone {
                x0_m: w[0],
                x1_m: w[1],
                shaft,
                sleeve,
            });
        }
        let mut nodes: Vec<Node> = xs
            .iter()
            .map(|&x| Node {
                x_m: x,
                shaft: PointTerms::default(),
                sleeves: Vec::new(),
            })
            .collect();
        let last = nodes.len() - 1;
        nodes[0].shaft.add_end(&rotor.shaft.left);
        nodes[last].shaft.add_end(&rotor.shaft.right);
        for st in &rotor.stations {
            let n = &mut nodes[nearest(st.position_m)].shaft;
            n.k_w += st.k_w;
            n.k_theta += st.k_theta;
            n.mass += st.mass_kg;
            n.inertia += st.diametral_inertia_kg_m2;
            n.polar += st.polar_inertia_kg_m2;
            n.c_w += st.c_w;
            n.c_theta += st.c_theta;
        }
        for (i, s) in rotor.sleeves.iter().enumerate() {
            let (a, b) = (nearest(s.start_m), nearest(s.end_m()));
            for (k, node) in nodes.iter_mut().enumerate().take(b + 1).skip(a) {
                let mut t = PointTerms::default();
                if k == a {
                    t.add_end(&s.body.left);
                }
                if k == b {
                    t.add_end(&s.body.right);
                }
                node.sleeves.push((i, t));
            }
        }
        Layout { zones, nodes }
    }
}

fn section_index(boundaries: &[f64], x: f64) -> usize {
    let n = boundaries.len() - 1;
    (0..n).find(|&i| x < boundaries[i + 1]).unwrap_or(n - 1)
}
