//! The OpenAPI schemas of the fixed-length arrays (feature `openapi`): utoipa states neither
//! the length nor the items' range of `[f64; N]`, so these say both.

use super::limits;

/// `n` numbers in `[min, max]`, for the fixed-length arrays (utoipa states neither the length
/// nor the items' range of `[f64; N]`).
pub(super) fn numbers_schema(
    n: usize,
    min: f64,
    max: f64,
    what: &str,
) -> utoipa::openapi::schema::Array {
    use utoipa::openapi::schema::{ArrayBuilder, KnownFormat, ObjectBuilder, SchemaFormat, Type};
    let number = ObjectBuilder::new()
        .schema_type(Type::Number)
        .format(Some(SchemaFormat::KnownFormat(KnownFormat::Double)))
        .minimum(Some(min))
        .maximum(Some(max));
    ArrayBuilder::new()
        .items(number)
        .min_items(Some(n))
        .max_items(Some(n))
        .description(Some(what))
        .build()
}

pub(super) fn area_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        2,
        1.0,
        limits::MAX_AREA_M,
        "`[W, H]`: the area is `[0, W] × [0, H]`, m.",
    )
}

/// A no-fly zone's outline: anywhere within an area's span around the area.
pub(super) fn polygon_m_schema() -> utoipa::openapi::schema::Array {
    outline_m_schema(-limits::MAX_AREA_M, 2.0 * limits::MAX_AREA_M)
}

/// The drawn area's outline: inside the area, so at most its largest side.
pub(super) fn area_polygon_m_schema() -> utoipa::openapi::schema::Array {
    outline_m_schema(0.0, limits::MAX_AREA_M)
}

fn outline_m_schema(min: f64, max: f64) -> utoipa::openapi::schema::Array {
    utoipa::openapi::schema::ArrayBuilder::new()
        .items(utoipa::openapi::RefOr::T(
            utoipa::openapi::schema::Schema::Array(numbers_schema(2, min, max, "`[x, y]`, m.")),
        ))
        .min_items(Some(3))
        .max_items(Some(limits::MAX_POLYGON_VERTICES))
        .description(Some("A simple polygon `[[x, y], ...]`, m (closed or not)."))
        .build()
}

pub(super) fn polygon_deg_schema() -> utoipa::openapi::schema::Array {
    utoipa::openapi::schema::ArrayBuilder::new()
        .items(utoipa::openapi::RefOr::T(utoipa::openapi::schema::Schema::Array(numbers_schema(
            2,
            -180.0,
            180.0,
            "`[lat, lon]`, degrees.",
        ))))
        .min_items(Some(3))
        .max_items(Some(limits::MAX_POLYGON_VERTICES))
        .description(Some(
            "A simple polygon `[[lat, lon], ...]` in WGS 84 degrees (closed or not); needs `geo_origin`.",
        ))
        .build()
}

pub(super) fn deg_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        2,
        -180.0,
        180.0,
        "`[lat, lon]` in WGS 84 degrees; needs `geo_origin`.",
    )
}

pub(super) fn depot_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        3,
        0.0,
        limits::MAX_AREA_M,
        "Depot and command centre `[x, y, z]`, m (inside the area, z at most `ecsn.alt_m[1]`).",
    )
}

pub(super) fn pos_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        2,
        0.0,
        limits::MAX_AREA_M,
        "Ground position `[x, y]`, m, inside the area.",
    )
}

pub(super) fn window_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(
        2,
        0.0,
        limits::MAX_TIME_S,
        "Service window `[a, b]`, `a ≤ b`: earliest and latest arrival, s from mission start.",
    )
}

pub(super) fn alt_schema() -> utoipa::openapi::schema::Array {
    numbers_schema(2, 0.0, limits::MAX_ALT_M, "`[h_min, h_max]`, m.")
}

/// The schema of [`Deployment::bs`]: at most [`limits::MAX_BS`] positions of exactly three
/// numbers (utoipa states neither for `Vec<[f64; 3]>`).
pub(super) fn positions_schema() -> utoipa::openapi::schema::Array {
    use utoipa::openapi::schema::{ArrayBuilder, KnownFormat, ObjectBuilder, SchemaFormat, Type};
    let number = ObjectBuilder::new()
        .schema_type(Type::Number)
        .format(Some(SchemaFormat::KnownFormat(KnownFormat::Double)))
        .minimum(Some(0.0))
        .maximum(Some(limits::MAX_AREA_M));
    let position = ArrayBuilder::new()
        .items(number)
        .min_items(Some(3))
        .max_items(Some(3));
    ArrayBuilder::new()
        .items(position)
        .max_items(Some(limits::MAX_BS))
        .description(Some(format!(
            "Station positions `[x, y, h]`, m: inside the area, `h` at most {} m.",
            limits::MAX_ALT_M
        )))
        .build()
}
