//! kinc's integration tests, compiled as one test binary.
mod robots;
