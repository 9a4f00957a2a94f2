//! A `Rotor` made in code keeps the invariants a rotor file's builder checks: parts that break
//! one are refused with the field named, so no solver sees a rotor that no file could describe.
mod common;
use rotormodal::model::{ModelError, Rotor, RotorParts};

fn exciter() -> Rotor {
    common::load("models/exciter-bearings.toml", &[])
}

/// One edit of the parts.
type Edit = Box<dyn FnOnce(&mut RotorParts)>;

fn refused(edit: impl FnOnce(&mut RotorParts)) -> String {
    let mut parts = exciter().into_parts();
    edit(&mut parts);
    match Rotor::from_parts(parts) {
        Err(e @ (ModelError::Invalid { .. } | ModelError::Unsupported(_))) => e.to_string(),
        other => panic!("expected a refusal, got {other:?}"),
    }
}

#[test]
fn parts_taken_apart_and_put_together_give_the_same_rotor() {
    let r = exciter();
    assert_eq!(Rotor::from_parts(r.clone().into_parts()).unwrap(), r);
}

#[test]
fn parts_that_break_an_invariant_are_refused_with_the_field_named() {
    let cases: Vec<(&str, Edit)> = vec![
        (
            "shaft.sections[0].length_m",
            Box::new(|p| p.shaft.sections[0].length_m = -1.0),
        ),
        (
            "shaft.sections[2].inner_diameter_m",
            Box::new(|p| p.shaft.sections[2].inner_diameter_m = 1.0),
        ),
        (
            "shaft.sections[1].material",
            Box::new(|p| p.shaft.sections[1].material = 7),
        ),
        (
            "materials[0].density_kg_m3",
            Box::new(|p| p.materials[0].density_kg_m3 = f64::NAN),
        ),
        (
            "materials[1].poisson_ratio",
            Box::new(|p| p.materials[1].poisson_ratio = 0.5),
        ),
        (
            "sleeves[0].contact.k_w",
            Box::new(|p| p.sleeves[0].contact[0].k_w = -1.0),
        ),
        (
            "sleeves[0].contact",
            Box::new(|p| p.sleeves[0].contact[0].length_m *= 0.5),
        ),
        (
            "sleeves[0].contact.1.k_theta",
            Box::new(|p| {
                let z = p.sleeves[0].contact[0];
                let half = rotormodal::model::ContactZone {
                    length_m: 0.5 * z.length_m,
                    ..z
                };
                p.sleeves[0].contact = vec![
                    half,
                    rotormodal::model::ContactZone {
                        k_theta: f64::NAN,
                        ..half
                    },
                ];
            }),
        ),
        (
            "sleeves[0].start_m",
            Box::new(|p| p.sleeves[0].start_m = 3.0),
        ),
        (
            "stations[1].position_m",
            Box::new(|p| p.stations[1].position_m = 99.0),
        ),
        (
            "stations[0].c_w",
            Box::new(|p| p.stations[0].c_w = f64::INFINITY),
        ),
        (
            "stations[1].position_m",
            Box::new(|p| p.stations[1].position_m = p.stations[0].position_m),
        ),
        ("shaft.sections", Box::new(|p| p.shaft.sections.clear())),
    ];
    for (field, edit) in cases {
        let message = refused(edit);
        assert!(message.contains(field), "{field}: {message}");
    }
    let overlap = refused(|p| {
        let mut twin = p.sleeves[0].clone();
        twin.name = "twin".into();
        p.sleeves.push(twin);
    });
    assert!(overlap.contains("overlap"), "{overlap}");
}
