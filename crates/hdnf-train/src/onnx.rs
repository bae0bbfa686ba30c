//! Export of a trained actor to ONNX (opset 13), built with the protobuf types that tract-onnx
//! ships (`tract_onnx::pb`). candle cannot write ONNX.
//!
//! The contract (the same for a policy trained elsewhere, see `hdnf_policy`):
//! - input `obs`, float32 `[N, D]`: one row per agent, `hdnf_core::env`'s observation layout;
//! - input `grid`, float32 `[1, 3, G, G]`: the downsampled outage grid (terminal, corridor,
//!   vertical);
//! - output `action`, float32 `[N, 4]`: `v_cmd` in `[−1, 1]³`, then the gate in `[0, 1]`;
//! - metadata `hdnf.*`: the environment settings the policy was trained with.

use std::collections::BTreeMap;

use prost::Message;
use tract_onnx::pb;

use crate::net::Actor;

/// The opset the export targets.
pub const OPSET: i64 = 13;

/// Builds the `ModelProto` of `actor`, with `meta` as `hdnf.<key>` metadata.
pub fn export(
    actor: &Actor,
    meta: &BTreeMap<String, String>,
) -> Result<pb::ModelProto, candle_core::Error> {
    let spec = actor.spec;
    let mut g = Graph::default();
    // Initializers: every parameter, by name.
    for (name, var) in &actor.params.vars {
        let dims: Vec<i64> = var.dims().iter().map(|&d| d as i64).collect();
        let data = var.as_tensor().flatten_all()?.to_vec1::<f32>()?;
        g.init_f32(name, &dims, data);
    }
    let f = spec.flag_index as i64;
    g.init_i64("c0", &[1], vec![0]);
    g.init_i64("c1", &[1], vec![1]);
    g.init_i64("c3", &[1], vec![3]);
    g.init_i64("c4", &[1], vec![4]);
    g.init_i64("cf", &[1], vec![f]);
    g.init_i64("cf1", &[1], vec![f + 1]);
    g.node("Flatten", &["grid"], "grid_flat", vec![attr_int("axis", 1)]);

    let h = match spec.per_agent {
        None => {
            g.linear("grid_flat", "grid_enc", "g_lin");
            g.node("Relu", &["g_lin"], "g", vec![]);
            g.linear("g", "grid_proj", "gp");
            g.node("MatMul", &["obs", "obs_in.w"], "h1_a", vec![]);
            g.node("Add", &["h1_a", "gp"], "h1_b", vec![]);
            g.node("Add", &["h1_b", "obs_in.b"], "h1_c", vec![]);
            g.node("Relu", &["h1_c"], "h1", vec![]);
            g.linear("h1", "hidden", "h_lin");
            g.node("Relu", &["h_lin"], "h", vec![]);
            "h".to_string()
        }
        Some(_) => {
            // One encoder per agent slot: the first N slots' weights, by a Slice on the
            // number of rows of `obs`.
            g.node("Shape", &["obs"], "obs_shape", vec![]);
            g.node("Slice", &["obs_shape", "c0", "c1", "c0"], "n", vec![]);
            for layer in ["grid_enc", "grid_proj", "obs_in", "hidden"] {
                for p in ["w", "b"] {
                    g.node(
                        "Slice",
                        &[&format!("{layer}.{p}"), "c0", "n", "c0"],
                        &format!("{layer}.{p}.sel"),
                        vec![],
                    );
                }
            }
            g.node("Unsqueeze", &["obs", "c1"], "obs3", vec![]);
            g.node("MatMul", &["grid_flat", "grid_enc.w.sel"], "g_a", vec![]);
            g.node("Add", &["g_a", "grid_enc.b.sel"], "g_b", vec![]);
            g.node("Relu", &["g_b"], "g", vec![]);
            g.node("MatMul", &["g", "grid_proj.w.sel"], "gp_a", vec![]);
            g.node("Add", &["gp_a", "grid_proj.b.sel"], "gp", vec![]);
            g.node("MatMul", &["obs3", "obs_in.w.sel"], "h1_a", vec![]);
            g.node("Add", &["h1_a", "gp"], "h1_b", vec![]);
            g.node("Add", &["h1_b", "obs_in.b.sel"], "h1_c", vec![]);
            g.node("Relu", &["h1_c"], "h1", vec![]);
            g.node("MatMul", &["h1", "hidden.w.sel"], "h_a", vec![]);
            g.node("Add", &["h_a", "hidden.b.sel"], "h_b", vec![]);
            g.node("Relu", &["h_b"], "h3", vec![]);
            g.node("Squeeze", &["h3", "c1"], "h", vec![]);
            "h".to_string()
        }
    };
    for r in 0..2 {
        g.linear(&h, &format!("head{r}.0"), &format!("z{r}_a"));
        g.node("Relu", &[&format!("z{r}_a")], &format!("z{r}_b"), vec![]);
        g.linear(&format!("z{r}_b"), &format!("head{r}.1"), &format!("z{r}"));
    }
    g.node("Slice", &["obs", "cf", "cf1", "c1"], "flag", vec![]);
    g.node("Sub", &["z1", "z0"], "dz", vec![]);
    g.node("Mul", &["dz", "flag"], "dzl", vec![]);
    g.node("Add", &["z0", "dzl"], "z", vec![]);
    g.node("Slice", &["z", "c0", "c3", "c1"], "zv", vec![]);
    g.node("Slice", &["z", "c3", "c4", "c1"], "zg", vec![]);
    g.node("Tanh", &["zv"], "v", vec![]);
    g.node("Sigmoid", &["zg"], "gate", vec![]);
    g.node(
        "Concat",
        &["v", "gate"],
        "action",
        vec![attr_int("axis", 1)],
    );

    let side = ((spec.grid_len / 3) as f64).sqrt().round() as i64;
    let graph = pb::GraphProto {
        name: "hdnf_policy".into(),
        node: g.nodes,
        initializer: g.inits,
        input: vec![
            value_info("obs", &[Dim::Sym("N"), Dim::Fixed(spec.obs_dim as i64)]),
            value_info(
                "grid",
                &[
                    Dim::Fixed(1),
                    Dim::Fixed(3),
                    Dim::Fixed(side),
                    Dim::Fixed(side),
                ],
            ),
        ],
        output: vec![value_info("action", &[Dim::Sym("N"), Dim::Fixed(4)])],
        ..Default::default()
    };
    Ok(pb::ModelProto {
        ir_version: 7,
        opset_import: vec![pb::OperatorSetIdProto {
            domain: String::new(),
            version: OPSET,
        }],
        producer_name: "hdnf-train".into(),
        producer_version: env!("CARGO_PKG_VERSION").into(),
        graph: Some(graph),
        metadata_props: meta
            .iter()
            .map(|(k, v)| pb::StringStringEntryProto {
                key: format!("hdnf.{k}"),
                value: v.clone(),
            })
            .collect(),
        ..Default::default()
    })
}

/// The serialised model.
pub fn to_bytes(model: &pb::ModelProto) -> Vec<u8> {
    model.encode_to_vec()
}

#[derive(Default)]
struct Graph {
    nodes: Vec<pb::NodeProto>,
    inits: Vec<pb::TensorProto>,
}

impl Graph {
    fn init_f32(&mut self, name: &str, dims: &[i64], data: Vec<f32>) {
        self.inits.push(pb::TensorProto {
            name: name.into(),
            dims: dims.to_vec(),
            data_type: pb::tensor_proto::DataType::Float as i32,
            float_data: data,
            ..Default::default()
        });
    }

    fn init_i64(&mut self, name: &str, dims: &[i64], data: Vec<i64>) {
        self.inits.push(pb::TensorProto {
            name: name.into(),
            dims: dims.to_vec(),
            data_type: pb::tensor_proto::DataType::Int64 as i32,
            int64_data: data,
            ..Default::default()
        });
    }

    fn node(
        &mut self,
        op: &str,
        inputs: &[&str],
        output: &str,
        attribute: Vec<pb::AttributeProto>,
    ) {
        self.nodes.push(pb::NodeProto {
            name: format!("{op}_{}", self.nodes.len()),
            op_type: op.into(),
            input: inputs.iter().map(|s| s.to_string()).collect(),
            output: vec![output.into()],
            attribute,
            ..Default::default()
        });
    }

    /// `x·W + b` for the parameters `layer.w`, `layer.b`.
    fn linear(&mut self, x: &str, layer: &str, out: &str) {
        let mm = format!("{out}_mm");
        self.node("MatMul", &[x, &format!("{layer}.w")], &mm, vec![]);
        self.node("Add", &[&mm, &format!("{layer}.b")], out, vec![]);
    }
}

fn attr_int(name: &str, i: i64) -> pb::AttributeProto {
    pb::AttributeProto {
        name: name.into(),
        r#type: pb::attribute_proto::AttributeType::Int as i32,
        i,
        ..Default::default()
    }
}

enum Dim {
    Fixed(i64),
    Sym(&'static str),
}

fn value_info(name: &str, dims: &[Dim]) -> pb::ValueInfoProto {
    use pb::tensor_shape_proto::{Dimension, dimension::Value};
    let dim = dims
        .iter()
        .map(|d| Dimension {
            value: Some(match d {
                Dim::Fixed(v) => Value::DimValue(*v),
                Dim::Sym(s) => Value::DimParam(s.to_string()),
            }),
            ..Default::default()
        })
        .collect();
    pb::ValueInfoProto {
        name: name.into(),
        r#type: Some(pb::TypeProto {
            value: Some(pb::type_proto::Value::TensorType(pb::type_proto::Tensor {
                elem_type: pb::tensor_proto::DataType::Float as i32,
                shape: Some(pb::TensorShapeProto { dim }),
            })),
            ..Default::default()
        }),
        ..Default::default()
    }
}

/// The actor stored in an ONNX file written by [`export`], rebuilt on candle from the model's
/// initializers (for the parity check of a shipped policy against tract).
pub fn actor_from_onnx(
    bytes: &[u8],
    dev: &candle_core::Device,
) -> Result<Actor, candle_core::Error> {
    use crate::net::{ActorSpec, Params};
    let bad = |m: &str| candle_core::Error::Msg(format!("not an hdnf-train export: {m}"));
    let model = pb::ModelProto::decode(bytes).map_err(|e| bad(&e.to_string()))?;
    let graph = model.graph.ok_or_else(|| bad("no graph"))?;
    let mut params = Params::default();
    for layer in crate::net::ACTOR_LAYERS {
        for p in ["w", "b"] {
            let name = format!("{layer}.{p}");
            let t = graph
                .initializer
                .iter()
                .find(|t| t.name == name)
                .ok_or_else(|| bad(&format!("no {name}")))?;
            let dims: Vec<usize> = t.dims.iter().map(|&d| d as usize).collect();
            let v = candle_core::Var::from_vec(t.float_data.clone(), dims, dev)?;
            params.vars.push((name, v));
        }
    }
    let dims = |n: &str| {
        params
            .get(n)
            .map(|t| t.dims().to_vec())
            .ok_or_else(|| bad(n))
    };
    let ge = dims("grid_enc.w")?;
    let oi = dims("obs_in.w")?;
    let h0 = dims("head0.0.w")?;
    let per_agent = if ge.len() == 3 { Some(ge[0]) } else { None };
    let off = ge.len() - 2;
    let spec = ActorSpec {
        obs_dim: oi[off],
        grid_len: ge[off],
        flag_index: oi[off] - 4,
        hidden: oi[off + 1],
        grid_hidden: ge[off + 1],
        head_hidden: h0[1],
        per_agent,
    };
    Actor::from_params(spec, params)
}
