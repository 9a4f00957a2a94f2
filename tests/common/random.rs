//! Random rotors for property tests.
use proptest::prelude::*;
use rotormodal::model::{
    Body, ContactZone, EndCondition, Material, Rotor, RotorParts, Section, Sleeve, Station, Theory,
};

pub fn steel() -> Material {
    Material {
        name: "steel".into(),
        youngs_modulus_pa: 210e9,
        density_kg_m3: 7800.0,
        poisson_ratio: 0.3,
        shear_coefficient: None,
    }
}

fn arb_section() -> impl Strategy<Value = Section> {
    (
        0.05f64..0.8,
        0.04f64..0.4,
        prop_oneof![Just(0.0), 0.1f64..0.8],
    )
        .prop_map(|(l, d, hollow)| Section {
            length_m: l,
            outer_diameter_m: d,
            inner_diameter_m: hollow * d,
            material: 0,
            shear_coefficient: None,
        })
}

/// End conditions with springs of 0 or 10^min_exp .. 1e12.
pub fn arb_end(min_exp: f64) -> impl Strategy<Value = EndCondition> {
    let k = move || prop_oneof![Just(0.0), (min_exp..12.0).prop_map(|a| 10f64.powf(a))];
    prop_oneof![
        Just(EndCondition::Free),
        Just(EndCondition::Pinned),
        Just(EndCondition::Clamped),
        (k(), k()).prop_map(|(k_w, k_theta)| EndCondition::Springs { k_w, k_theta }),
    ]
}

/// An optional station: a disk with mass and diametral inertia, sometimes on springs.
#[allow(clippy::type_complexity)]
fn arb_station() -> impl Strategy<Value = Option<(f64, f64, f64, f64, f64)>> {
    prop::option::of((
        0.05f64..0.95,
        0.0f64..40.0,
        0.0f64..0.5,
        prop_oneof![Just(0.0), (4.0f64..10.0).prop_map(|a| 10f64.powf(a))],
        prop_oneof![Just(0.0), (3.0f64..8.0).prop_map(|a| 10f64.powf(a))],
    ))
}

/// A stepped shaft of 2..=max_sections sections, optionally with a sleeve over a run of them.
pub fn arb_rotor(max_sections: usize, sleeve: bool) -> impl Strategy<Value = Rotor> {
    arb_rotor_with(max_sections, sleeve, 2.0)
}

/// As [`arb_rotor`], with end springs down to 10^min_spring_exp and an optional station.
pub fn arb_rotor_with(
    max_sections: usize,
    sleeve: bool,
    min_spring_exp: f64,
) -> impl Strategy<Value = Rotor> {
    (
        (
            prop::collection::vec(arb_section(), 2..=max_sections),
            arb_station(),
        ),
        arb_end(min_spring_exp),
        arb_end(min_spring_exp),
        any::<bool>(),
        0usize..100,
        (6.0f64..10.0, 5.0f64..9.0),
        (0.6f64..1.6, 1.05f64..1.6),
    )
        .prop_map(
            move |((sections, station), left, right, with_sleeve, pick, (kw, kt), (rho_f, d_f))| {
                let mut r = RotorParts {
                    name: "random".into(),
                    materials: vec![
                        steel(),
                        Material {
                            name: "soft".into(),
                            youngs_modulus_pa: 80e9,
                            density_kg_m3: 7800.0 * rho_f,
                            poisson_ratio: 0.3,
                            shear_coefficient: None,
                        },
                    ],
                    shaft: Body {
                        sections,
                        left,
                        right,
                    },
                    sleeves: vec![],
                    stations: vec![],
                    theory: Theory::default(),
                };
                if let Some((frac, mass, inertia, k_w, k_theta)) = station {
                    r.stations.push(Station {
                        name: "disk".into(),
                        position_m: frac * r.shaft.length_m(),
                        mass_kg: mass,
                        diametral_inertia_kg_m2: inertia,
                        polar_inertia_kg_m2: 2.0 * inertia,
                        k_w,
                        k_theta,
                        c_w: 0.0,
                        c_theta: 0.0,
                    });
                }
                if sleeve && with_sleeve {
                    let i = pick % r.shaft.sections.len();
                    let start: f64 = r.shaft.sections[..i].iter().map(|s| s.length_m).sum();
                    let host = &r.shaft.sections[i];
                    r.sleeves.push(Sleeve {
                        name: "sleeve".into(),
                        start_m: start,
                        body: Body {
                            sections: vec![Section {
                                length_m: host.length_m,
                                outer_diameter_m: host.outer_diameter_m * d_f + 0.02,
                                inner_diameter_m: host.outer_diameter_m,
                                material: 1,
                                shear_coefficient: None,
                            }],
                            left: EndCondition::Free,
                            right: EndCondition::Free,
                        },
                        contact: vec![ContactZone {
                            length_m: host.length_m,
                            k_w: 10f64.powf(kw),
                            k_theta: 10f64.powf(kt),
                        }],
                    });
                }
                Rotor::from_parts(r).expect("the generator makes valid rotors")
            },
        )
}
