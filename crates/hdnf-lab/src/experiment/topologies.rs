//! `topologies`: chain, tree and mesh backhaul graphs with their λ2.

use super::*;

/// A named graph: node positions and edges.
type Graph = (&'static str, Vec<(f64, f64)>, Vec<(usize, usize)>);

/// One backbone graph of `topologies`: a name, node positions (node 0 the depot) and edges.
pub(super) fn topology_graphs() -> Vec<Graph> {
    // Seven nodes: the depot and six stations.
    let chain: Vec<(f64, f64)> = (0..7).map(|i| (i as f64, 0.0)).collect();
    let tree = vec![
        (0.0, 0.0),
        (-2.0, -1.0),
        (0.0, -1.0),
        (2.0, -1.0),
        (-3.0, -2.0),
        (-1.0, -2.0),
        (2.0, -2.0),
    ];
    // A ring of six stations with its three diameters, the depot below linked to the three
    // nearest.
    let mesh: Vec<(f64, f64)> = (0..7)
        .map(|i| {
            if i == 0 {
                (0.0, -3.2)
            } else {
                let a = (30.0 + 60.0 * (i - 1) as f64).to_radians();
                (2.0 * a.cos(), 2.0 * a.sin())
            }
        })
        .collect();
    let mut mesh_edges: Vec<(usize, usize)> = vec![(0, 4), (0, 5), (0, 6)];
    mesh_edges.extend((1..7).map(|i| (i, if i == 6 { 1 } else { i + 1 })));
    mesh_edges.extend([(1, 4), (2, 5), (3, 6)]);
    vec![
        ("chain", chain, (0..6).map(|i| (i, i + 1)).collect()),
        (
            "tree",
            tree,
            vec![(0, 1), (0, 2), (0, 3), (1, 4), (1, 5), (3, 6)],
        ),
        ("mesh", mesh, mesh_edges),
    ]
}

pub(super) fn topologies(dir: &Path) -> Result<(), LabError> {
    let lambda_req = hdnf_core::scenario::Weights::default().lambda_req;
    let mut csv = String::from("topology,nodes,edges,lambda2,c_conn\n");
    let mut panels = Vec::new();
    let mut md = String::from(
        "# topologies\n\n`hdnf experiment topologies`: three backhaul graphs of the depot and six stations, with the \
         algebraic connectivity λ2 of their Laplacian (`hdnf_core::backhaul::lambda2`) and C_conn = min(λ2 / λ_req, 1) \
         (SPEC §4).\n\n| topology | nodes | edges | λ2 | C_conn |\n|---|---:|---:|---:|---:|\n",
    );
    for (name, nodes, edges) in topology_graphs() {
        let n = nodes.len();
        let mut adj = vec![vec![false; n]; n];
        for &(i, j) in &edges {
            adj[i][j] = true;
            adj[j][i] = true;
        }
        let l2 = hdnf_core::backhaul::lambda2(&adj);
        let c_conn = hdnf_core::backhaul::c_conn(l2, lambda_req);
        let _ = writeln!(csv, "{name},{n},{},{l2:.6},{c_conn:.6}", edges.len());
        let _ = writeln!(
            md,
            "| {name} | {n} | {} | {l2:.3} | {c_conn:.3} |",
            edges.len()
        );
        panels.push(GraphPanel {
            title: format!("{name}: λ2 = {l2:.3}"),
            nodes,
            edges,
        });
    }
    md.push_str("\n![topologies](topologies.png)\n");
    hdnf_plot::graph_panels(
        &dir.join("topologies"),
        "backhaul topologies (square: the depot)",
        &panels,
    )?;
    write(&dir.join("topologies.csv"), &csv)?;
    write(&dir.join("topologies.md"), &md)?;
    Ok(())
}
