//! kinc's integration tests, compiled as one test binary.
mod classes;
mod corpus;
mod dh_arms;
mod generated;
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
