//! Hand-computed small cases in the `check(input, expect)` style.
//!
//! Input format: a header `cell DX DY DZ minh M w W`, then one block per layer, `zK:` followed
//! by one row per `iy` (row 0 first) with one character per `ix`:
//! `.` open (penalty 0), `1`–`9` open with that penalty, `#` blocked, `S` start, `G` goal,
//! `g` blocked goal, `@` start and goal. Start and goal have penalty 0 unless blocked.
//!
//! Output: the verdict line, the path, and each layer with the path's interior nodes as `*`
//! (`X` where the interior node is blocked).

use expect_test::{Expect, expect};
use hdnf_astar::{Lattice, NodeClass, Searcher, astar};

struct Map {
    lattice: Lattice,
    classes: Vec<NodeClass>,
    start: usize,
    goal: usize,
    w: f64,
    chars: Vec<char>,
}

fn parse(input: &str) -> Map {
    let mut lines = input.lines().map(str::trim).filter(|l| !l.is_empty());
    let header: Vec<&str> = lines.next().expect("header").split_whitespace().collect();
    let num = |i: usize| header[i].parse::<f64>().expect("number");
    assert_eq!((header[0], header[4], header[6]), ("cell", "minh", "w"));
    let cell_m = [num(1), num(2), num(3)];
    let minh = header[5].parse::<usize>().expect("minh");
    let w = num(7);
    let mut layers: Vec<Vec<Vec<char>>> = Vec::new();
    for line in lines {
        if line.starts_with('z') && line.ends_with(':') {
            layers.push(Vec::new());
        } else {
            layers
                .last_mut()
                .expect("layer header first")
                .push(line.chars().collect());
        }
    }
    let (nz, ny, nx) = (layers.len(), layers[0].len(), layers[0][0].len());
    let lattice = Lattice::new(nx, ny, nz, cell_m, minh).expect("lattice");
    let (mut start, mut goal) = (None, None);
    let mut classes = vec![NodeClass::Open { penalty: 0.0 }; lattice.len()];
    let mut chars = vec!['.'; lattice.len()];
    for (iz, layer) in layers.iter().enumerate() {
        assert_eq!(layer.len(), ny, "rows of layer {iz}");
        for (iy, row) in layer.iter().enumerate() {
            assert_eq!(row.len(), nx, "row {iy} of layer {iz}");
            for (ix, &ch) in row.iter().enumerate() {
                let v = lattice.index(ix, iy, iz).expect("in range");
                chars[v] = ch;
                classes[v] = match ch {
                    '#' | 'g' => NodeClass::Blocked,
                    '1'..='9' => NodeClass::Open {
                        penalty: f64::from(ch as u8 - b'0'),
                    },
                    _ => NodeClass::Open { penalty: 0.0 },
                };
                if matches!(ch, 'S' | '@') {
                    start = Some(v);
                }
                if matches!(ch, 'G' | 'g' | '@') {
                    goal = Some(v);
                }
            }
        }
    }
    Map {
        lattice,
        classes,
        start: start.expect("S"),
        goal: goal.expect("G"),
        w,
        chars,
    }
}

fn render(map: &Map) -> String {
    let mut calls = vec![0u32; map.lattice.len()];
    let result = astar(&map.lattice, map.start, map.goal, map.w, |v| {
        calls[v] += 1;
        map.classes[v]
    });
    assert!(
        calls.iter().all(|&c| c <= 1),
        "class asked twice for a node"
    );
    assert_eq!(calls[map.start], 0, "class asked for the start node");
    // A reused searcher gives the same answer.
    let mut searcher = Searcher::new(&map.lattice);
    for _ in 0..2 {
        let again = searcher.search(&map.lattice, map.start, map.goal, map.w, |v| map.classes[v]);
        assert_eq!(again, result);
    }
    let path = match result {
        Ok(path) => path,
        Err(e) => return format!("error: {e}\n"),
    };
    let l = &map.lattice;
    let mut out = format!(
        "feasible={} outages={} cost={:.6} length_m={:.6}\npath:",
        path.feasible, path.outage_nodes, path.cost, path.length_m
    );
    for &v in &path.nodes {
        let (x, y, z) = l.coords(v).expect("in range");
        out += &format!(" ({x},{y},{z})");
    }
    out.push('\n');
    let mut chars = map.chars.clone();
    let interior = path.nodes.len().saturating_sub(2);
    for &v in path.nodes.iter().skip(1).take(interior) {
        chars[v] = if map.classes[v] == NodeClass::Blocked {
            'X'
        } else {
            '*'
        };
    }
    for iz in 0..l.nz {
        out += &format!("z{iz}:\n");
        for iy in 0..l.ny {
            let row: String = (0..l.nx)
                .map(|ix| chars[ix + l.nx * (iy + l.ny * iz)])
                .collect();
            out += &format!("  {row}\n");
        }
    }
    out
}

fn check(input: &str, expect: Expect) {
    expect.assert_eq(&render(&parse(input)));
}

#[test]
fn straight_line() {
    // 4 moves of 10 m, weight 1.
    check(
        "cell 10 10 10 minh 0 w 1
         z0:
         S...G",
        expect![[r#"
            feasible=true outages=0 cost=40.000000 length_m=40.000000
            path: (0,0,0) (1,0,0) (2,0,0) (3,0,0) (4,0,0)
            z0:
              S***G
        "#]],
    );
}

#[test]
fn forced_climb_because_of_the_horizontal_rule() {
    // No horizontal move touches layer 0: climb 5 m, fly 2 × 10 m on layer 1, descend 5 m.
    // Length 30 m, weight 2 → cost 60.
    check(
        "cell 10 10 5 minh 1 w 2
         z0:
         S.G
         z1:
         ...
         z2:
         ...",
        expect![[r#"
            feasible=true outages=0 cost=60.000000 length_m=30.000000
            path: (0,0,0) (0,0,1) (1,0,1) (2,0,1) (2,0,0)
            z0:
              S.G
            z1:
              ***
            z2:
              ...
        "#]],
    );
}

#[test]
fn diagonal_climb_above_the_horizontal_layer() {
    // Vertical 5 m to layer 1, then 10 m along x, then the (1,0,1) diagonal up:
    // sqrt(10² + 5²) = 11.180340; total 26.180340. The tie with "diagonal first" is broken by
    // the penalty 1 at (1,0,2). Climbing to layer 2 first would cost 5 + 5 + 20 = 30.
    check(
        "cell 10 10 5 minh 1 w 1
         z0:
         S..
         z1:
         ...
         z2:
         .1G",
        expect![[r#"
            feasible=true outages=0 cost=26.180340 length_m=26.180340
            path: (0,0,0) (0,0,1) (1,0,1) (2,0,2)
            z0:
              S..
            z1:
              **.
            z2:
              .1G
        "#]],
    );
}

#[test]
fn one_3d_diagonal_move() {
    // sqrt(3² + 4² + 12²) = 13.
    check(
        "cell 3 4 12 minh 0 w 1
         z0:
         S.
         ..
         z1:
         ..
         .G",
        expect![[r#"
            feasible=true outages=0 cost=13.000000 length_m=13.000000
            path: (0,0,0) (1,1,1)
            z0:
              S.
              ..
            z1:
              ..
              .G
        "#]],
    );
}

#[test]
fn penalty_steers_around_a_weak_node() {
    // Straight: 1 + 5 + 1 = 7. Around the penalty-5 node: 2·sqrt(2) = 2.828427.
    check(
        "cell 1 1 1 minh 0 w 1
         z0:
         S5G
         ...",
        expect![[r#"
            feasible=true outages=0 cost=2.828427 length_m=2.828427
            path: (0,0,0) (1,1,0) (2,0,0)
            z0:
              S5G
              .*.
        "#]],
    );
}

#[test]
fn detour_around_a_blocked_wall() {
    // Down 1, diagonal, diagonal, up 1: 2 + 2·sqrt(2) = 4.828427.
    check(
        "cell 1 1 1 minh 0 w 1
         z0:
         S#G
         .#.
         ...",
        expect![[r#"
            feasible=true outages=0 cost=4.828427 length_m=4.828427
            path: (0,0,0) (0,1,0) (1,2,0) (2,1,0) (2,0,0)
            z0:
              S#G
              *#*
              .*.
        "#]],
    );
}

#[test]
fn fallback_through_a_wall_minimises_outages_first() {
    // Every path crosses column 1 (all blocked). Straight along row 0 costs 3 but enters two
    // blocked nodes; through (1,1) and the gap (2,2) it enters one:
    // 3·sqrt(2) + 1 = 5.242641.
    check(
        "cell 1 1 1 minh 0 w 1
         z0:
         S##G
         .##.
         .#..",
        expect![[r#"
            feasible=false outages=1 cost=5.242641 length_m=5.242641
            path: (0,0,0) (1,1,0) (2,2,0) (3,1,0) (3,0,0)
            z0:
              S##G
              .X#*
              .#*.
        "#]],
    );
}

#[test]
fn blocked_goal_is_one_outage() {
    // The goal itself is blocked: it counts as an outage, with motion cost only:
    // 2 + 9 (penalty of the middle node) + 2 = 13.
    check(
        "cell 2 2 2 minh 0 w 1
         z0:
         S9g",
        expect![[r#"
            feasible=false outages=1 cost=13.000000 length_m=4.000000
            path: (0,0,0) (1,0,0) (2,0,0)
            z0:
              S*g
        "#]],
    );
}

#[test]
fn start_equals_goal() {
    check(
        "cell 1 1 1 minh 0 w 1
         z0:
         .@.",
        expect![[r#"
            feasible=true outages=0 cost=0.000000 length_m=0.000000
            path: (1,0,0)
            z0:
              .@.
        "#]],
    );
}

#[test]
fn no_horizontal_layer_means_unreachable() {
    check(
        "cell 1 1 1 minh 1 w 1
         z0:
         S.G",
        expect![[r#"
            error: goal node 2 cannot be reached from start node 0
        "#]],
    );
}
