//! kinc's integration tests, compiled as one test binary.
mod classes;
mod compiles;
mod corpus;
mod generated;
mod hostile;
mod ik;
mod ik_cases;
mod robots;
mod schema;
mod seed;
mod snapshots;
mod subproblems;
mod urdf_real;
mod xacro_expr;
mod xacro_real;
