use rotormodal::model::*;
fn main() {
    let r = Rotor::from_file("models/exciter.toml".as_ref(), &[]).unwrap();
    let p = PaperMatrix::new(&r);
    for f in [111.6809863342, 111.68, 111.0] {
        let q = p.matrix(2.0*std::f64::consts::PI*f);
        let sv = q.clone().singular_values();
        let mut v: Vec<f64> = sv.iter().copied().collect(); v.sort_by(f64::total_cmp);
        let zero_cols: Vec<usize> = (0..q.ncols()).filter(|&j| q.column(j).iter().all(|x| x.norm()==0.0)).collect();
        let nan = q.iter().any(|x| !x.re.is_finite() || !x.im.is_finite());
        println!("{f}: {:?} .. {:?} zero cols {:?} nan {nan}", &v[..3], &v[v.len()-2..], zero_cols);
    }
}
