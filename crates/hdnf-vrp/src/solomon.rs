//! Reader for Solomon VRPTW instance files (C101, R201, ...).
//!
//! The layout is: a name line; a `VEHICLE` block whose `NUMBER CAPACITY` header is followed by
//! one line with the fleet size and the capacity; a `CUSTOMER` block whose `CUST NO. ...` header
//! is followed by one row per node with seven numbers: number, x, y, demand, ready time, due
//! date, service time. The first row is the depot; its due date becomes
//! [`Instance::depot_due_s`]. Blank lines and `\r\n` line ends are accepted.
//!
//! The instance uses unrounded Euclidean distances, speed 1.0, [`Objective::Distance`], no
//! energy limit, and the file's fleet size. Customer ids are the `CUST NO.` column.

use crate::{Customer, Instance, Objective};

/// A Solomon file that could not be read: the 1-based line number, the field, and what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}: {field}: {message}")]
pub struct ParseError {
    /// 1-based line number (the line after the last one when something is missing at the end).
    pub line: usize,
    /// The field, named as in the file's headers (`VEHICLE NUMBER`, `DUE DATE`, ...).
    pub field: &'static str,
    pub message: String,
}

const COLUMNS: [&str; 7] = [
    "CUST NO.",
    "XCOORD.",
    "YCOORD.",
    "DEMAND",
    "READY TIME",
    "DUE DATE",
    "SERVICE TIME",
];

fn err(line: usize, field: &'static str, message: impl Into<String>) -> ParseError {
    ParseError {
        line,
        field,
        message: message.into(),
    }
}

fn number(tok: Option<&str>, line: usize, field: &'static str) -> Result<f64, ParseError> {
    let tok = tok.ok_or_else(|| err(line, field, "missing"))?;
    let v: f64 = tok
        .parse()
        .map_err(|_| err(line, field, format!("not a number: {tok:?}")))?;
    if !v.is_finite() {
        return Err(err(line, field, format!("not finite: {tok:?}")));
    }
    Ok(v)
}

fn integer<T: std::str::FromStr>(
    tok: Option<&str>,
    line: usize,
    field: &'static str,
) -> Result<T, ParseError> {
    let tok = tok.ok_or_else(|| err(line, field, "missing"))?;
    tok.parse()
        .map_err(|_| err(line, field, format!("not a non-negative integer: {tok:?}")))
}

/// Parses a Solomon file into an [`Instance`].
pub fn parse(text: &str) -> Result<Instance, ParseError> {
    parse_named(text).map(|(_, inst)| inst)
}

/// Parses a Solomon file into its name (the first non-blank line) and an [`Instance`].
pub fn parse_named(text: &str) -> Result<(String, Instance), ParseError> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty());
    let last_line = text.lines().count() + 1;

    let (_, name) = lines.next().ok_or_else(|| err(1, "name", "empty file"))?;
    let name = name.to_string();

    // The fleet: the line after the `NUMBER CAPACITY` header.
    loop {
        let (_, l) = lines
            .next()
            .ok_or_else(|| err(last_line, "VEHICLE NUMBER", "no `NUMBER CAPACITY` header"))?;
        if l.to_ascii_uppercase().starts_with("NUMBER") {
            break;
        }
    }
    let (ln, l) = lines
        .next()
        .ok_or_else(|| err(last_line, "VEHICLE NUMBER", "missing"))?;
    let mut toks = l.split_whitespace();
    let vehicles: usize = integer(toks.next(), ln, "VEHICLE NUMBER")?;
    let capacity = number(toks.next(), ln, "CAPACITY")?;
    if toks.next().is_some() {
        return Err(err(ln, "CAPACITY", "unexpected extra field"));
    }

    // The node table: the rows after the `CUST NO.` header.
    loop {
        let (_, l) = lines
            .next()
            .ok_or_else(|| err(last_line, "CUST NO.", "no `CUST NO.` header"))?;
        if l.to_ascii_uppercase().starts_with("CUST NO") {
            break;
        }
    }
    let mut depot = None;
    let mut customers = Vec::new();
    for (ln, l) in lines {
        let mut toks = l.split_whitespace();
        let id: u32 = integer(toks.next(), ln, COLUMNS[0])?;
        let mut v = [0.0; 6];
        for (k, slot) in v.iter_mut().enumerate() {
            *slot = number(toks.next(), ln, COLUMNS[k + 1])?;
        }
        if toks.next().is_some() {
            return Err(err(ln, "SERVICE TIME", "unexpected extra field"));
        }
        let [x, y, demand, ready_s, due_s, service_s] = v;
        if depot.is_none() {
            depot = Some(([x, y], due_s));
        } else {
            customers.push(Customer {
                id,
                pos: [x, y],
                demand,
                ready_s,
                due_s,
                service_s,
            });
        }
    }
    let (depot_pos, depot_due) = depot.ok_or_else(|| err(last_line, "CUST NO.", "no depot row"))?;
    Ok((
        name,
        Instance {
            depot_pos,
            depot_due_s: Some(depot_due),
            customers,
            vehicles,
            capacity,
            speed: 1.0,
            energy: None,
            objective: Objective::Distance,
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    const TINY: &str = "T1\r\n\r\nVEHICLE\r\nNUMBER     CAPACITY\r\n  2   50\r\n\r\nCUSTOMER\r\n\
CUST NO.  XCOORD.   YCOORD.    DEMAND   READY TIME  DUE DATE   SERVICE   TIME\r\n \r\n\
    0      0   0   0   0   100   0\r\n    7      3   4   10   5   50   2\r\n";

    #[test]
    fn parses_tiny_file() {
        let (name, inst) = parse_named(TINY).unwrap();
        assert_eq!(name, "T1");
        assert_eq!(inst.vehicles, 2);
        assert_eq!(inst.capacity, 50.0);
        assert_eq!(inst.depot_due_s, Some(100.0));
        assert_eq!(inst.customers.len(), 1);
        let c = &inst.customers[0];
        assert_eq!((c.id, c.pos, c.demand), (7, [3.0, 4.0], 10.0));
        assert_eq!((c.ready_s, c.due_s, c.service_s), (5.0, 50.0, 2.0));
    }

    fn check(input: &str, expect: &str) {
        let got = match parse(input) {
            Ok(_) => "ok".to_string(),
            Err(e) => e.to_string(),
        };
        assert_eq!(got, expect, "input:\n{input}");
    }

    #[test]
    fn errors_name_line_and_field() {
        check("", "line 1: name: empty file");
        check(
            "X\nVEHICLE\n",
            "line 3: VEHICLE NUMBER: no `NUMBER CAPACITY` header",
        );
        check(
            "X\nNUMBER CAPACITY\n two 5\n",
            "line 3: VEHICLE NUMBER: not a non-negative integer: \"two\"",
        );
        check("X\nNUMBER CAPACITY\n 2\n", "line 3: CAPACITY: missing");
        check(
            "X\nNUMBER CAPACITY\n 2 5\nCUSTOMER\nCUST NO.\n",
            "line 6: CUST NO.: no depot row",
        );
        check(
            "X\nNUMBER CAPACITY\n 2 5\nCUST NO.\n0 0 0 0 0 10 0\n1 1 1 1 0 abc 0\n",
            "line 6: DUE DATE: not a number: \"abc\"",
        );
        check(
            "X\nNUMBER CAPACITY\n 2 5\nCUST NO.\n0 0 0 0 0 10 0\n1 1 1 1 0 9\n",
            "line 6: SERVICE TIME: missing",
        );
        check(
            "X\nNUMBER CAPACITY\n 2 5\nCUST NO.\n0 0 0 0 0 10 0\n1 1 1 1 0 9 1 1\n",
            "line 6: SERVICE TIME: unexpected extra field",
        );
        check(
            "X\nNUMBER CAPACITY\n 2 5\nCUST NO.\n0 0 0 0 0 10 0\n1 1 NaN 1 0 9 1\n",
            "line 6: YCOORD.: not finite: \"NaN\"",
        );
        check("X\nNUMBER CAPACITY\n 2 5\nCUST NO.\n0 0 0 0 0 10 0\n", "ok");
    }
}
