//! The delimited-text reader's parsers.
use super::body::{parse_body, parse_chunk, parse_chunk_fast};
use super::*;

fn names(n: usize) -> Vec<String> {
    (0..n).map(|i| format!("c{i}")).collect()
}

/// The one-pass parser and the careful one agree on everything the one-pass parser
/// accepts: blanks around numbers, CRLF, blank and comment lines, every number format.
#[test]
fn one_pass_parser_agrees_with_the_careful_one() {
    let text = "1.5, -2e-3 ,+3\r\n\n# note, 1, 2\n  4.25e+2,5,6 \r\n\r\n.5,-0.0,7E1\n8,9,10";
    let (mut a, mut b) = (vec![Vec::new(); 3], vec![Vec::new(); 3]);
    let lines = parse_chunk_fast(text.as_bytes(), b',', &mut a).expect("fast path");
    parse_chunk(
        text.as_bytes(),
        (Delim::Byte(b','), CellRules::default()),
        3,
        &names(3),
        &mut b,
    )
    .unwrap();
    assert_eq!(a, b);
    assert_eq!(a[0], vec![1.5, 425.0, 0.5, 8.0]);
    assert_eq!(lines, text.bytes().filter(|c| *c == b'\n').count());
    // A delimiter at the end of a line is an empty last field, for both.
    let trailing = "1,2,3,\n4,5,6, \r\n";
    let (mut a, mut b) = (vec![Vec::new(); 3], vec![Vec::new(); 3]);
    parse_chunk_fast(trailing.as_bytes(), b',', &mut a).expect("fast path");
    parse_chunk(
        trailing.as_bytes(),
        (Delim::Byte(b','), CellRules::default()),
        3,
        &names(3),
        &mut b,
    )
    .unwrap();
    assert_eq!(a, b);
    assert_eq!(a[2], vec![3.0, 6.0]);
    // Anything else sends it back to the careful parser.
    for bad in [
        "1,2\n",
        "1,2,3,4\n",
        "1,x,3\n",
        "1,inf,3\n",
        "1;2;3\n",
        "1,2,3\rx\n",
        " \n",
    ] {
        let mut c = vec![Vec::new(); 3];
        assert!(
            parse_chunk_fast(bad.as_bytes(), b',', &mut c).is_none(),
            "{bad:?}"
        );
    }
}

/// An error in a later chunk (parsed on another thread) is reported at its line in the
/// file, and the values before it are not half-kept.
#[test]
fn errors_in_a_later_chunk_name_their_line() {
    let mut body = String::new();
    for i in 0..200_000 {
        body += &format!("{i},{}.5,{}\n", i % 7, i % 3);
    }
    body += "5,oops,6\n7,8,9\n";
    let mut out = vec![Vec::new(); 3];
    let e = parse_body(
        body.as_bytes(),
        (Delim::Byte(b','), CellRules::default()),
        3,
        2,
        "f.csv",
        &names(3),
        &mut out,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("200002") && e.contains("`oops`") && e.contains("c1"),
        "{e}"
    );
    let mut out = vec![Vec::new(); 3];
    let n = parse_body(
        body.as_bytes()[..body.len() - "5,oops,6\n7,8,9\n".len()].as_ref(),
        (Delim::Byte(b','), CellRules::default()),
        3,
        2,
        "f.csv",
        &names(3),
        &mut out,
    )
    .unwrap();
    assert_eq!(n, 200_000);
    assert_eq!(out[0].len(), 200_000);
    assert!(out[0].iter().enumerate().all(|(i, v)| *v == i as f64));
}
