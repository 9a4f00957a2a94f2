use rotormodal::model::*;
fn main() {
    let cases = [(0.0, 0.0), (1e11, 1e5), (1e8, 1e8), (1e4, 1e10)];
    for (kw, kt) in cases {
        let mut sets = vec![];
        for side in ["left", "right"] {
            sets.push((format!("shaft.{side}.k_w"), kw.to_string()));
            sets.push((format!("shaft.{side}.k_theta"), kt.to_string()));
        }
        let r = Rotor::from_file("models/stepped-rotor.toml".as_ref(), &sets).unwrap();
        let s = ExactSolver::new(&r);
        let t = std::time::Instant::now();
        let f = s.natural_frequencies(SearchLimit::Band { fmin_hz: 0.0, fmax_hz: 5000.0 }).unwrap();
        println!("{kw:e} {kt:e} rigid={} {:?} {:?}", f.rigid_body_modes, f.frequencies_hz.iter().map(|x| (x*10.0).round()/10.0).collect::<Vec<_>>(), t.elapsed());
    }
    let r = Rotor::from_file("models/exciter.toml".as_ref(), &[]).unwrap();
    let s = ExactSolver::new(&r);
    let f = s.natural_frequencies(SearchLimit::Count { count: 6, fmax_hz: None }).unwrap();
    println!("exciter rigid={} {:?}", f.rigid_body_modes, f.frequencies_hz);
    let p = PaperMatrix::new(&r);
    for x in &f.frequencies_hz { let i = p.indicators(2.0*std::f64::consts::PI* *x); let j = p.indicators(2.0*std::f64::consts::PI* *x*1.001); println!("{x} h={:e} q={:e}  off: h={:e}", i.h, i.q_abs, j.h); }
}
