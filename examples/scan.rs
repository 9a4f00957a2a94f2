use rotormodal::model::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let r = Rotor::from_file(args[1].as_ref(), &[]).unwrap();
    let p = PaperMatrix::new(&r);
    let (a, b, n): (f64, f64, usize) = (args[2].parse().unwrap(), args[3].parse().unwrap(), args[4].parse().unwrap());
    for i in 0..=n { let f = a + (b-a)*i as f64/n as f64; let x = p.indicators(2.0*std::f64::consts::PI*f); println!("{f:.6} {:e} {:e}", x.h, x.q_abs); }
}
