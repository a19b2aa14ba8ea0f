# yaml-language-server: $schema=../../schemas/kinc-robot.schema.json
#
# A robot whose names try to hijack what kinc writes (issue 11): newlines that would start a
# line of code after a `//` comment or a new `cargo:` directive after `cargo:warning=`, a
# carriage return, ESC and BEL for the terminal, a bidi override. The axis of `j1` has length 2
# so that kinc-build prints a warning naming the joint. tests/it/hostile.rs checks that the
# build script's directive did not get through (`KINC_INJECTED` is unset).
name: "hostile\n pub fn injected() {}"
links: ["base\r\n#[cfg(any())]", "upper\e[2J\a", "fore\u202Earm"]
joints:
  - name: "j1\ncargo:rustc-env=KINC_INJECTED=1\ncargo:rustc-cfg=kinc_injected"
    type: revolute
    parent: "base\r\n#[cfg(any())]"
    child: "upper\e[2J\a"
    axis: [0, 0, 2]
    limits: {lower: -2, upper: 2}
  - name: "j2 */ pub fn injected() {} /*"
    type: revolute
    parent: "upper\e[2J\a"
    child: "fore\u202Earm"
    axis: [0, 0, 1]
    origin: {xyz: [0.5, 0, 0]}
    limits: {lower: -2, upper: 2}
frames:
  - {name: "tip\"); pub fn injected() {} (\"", link: "fore\u202Earm", origin: {xyz: [0.4, 0, 0]}}
