//! kinc's integration tests, compiled as one test binary.
mod classes;
mod corpus;
mod generated;
mod ik;
mod ik_cases;
mod request;
mod robots;
mod schema;
mod search;
mod seed;
mod singular_bands;
mod snapshots;
mod subproblems;
mod urdf_real;
mod xacro_expr;
mod xacro_real;
