#!/usr/bin/env bash
# Retakes the studio's pictures in docs/img (README.md and docs/studio.md show them) from the
# scenarios beside them, under Xvfb with 4x multisampling. Usage: scripts/studio_screenshots.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
studio="$build/studio/sinew-studio"
img=docs/img
shot() {  # WIDTHxHEIGHT, then the studio's arguments
  local size=$1
  shift
  xvfb-run -a -s "-screen 0 ${size}x24" "$studio" --samples 4 "$@"
}
shot 1280x720 --screenshot $img/studio_default.png
shot 1280x720 --scenario $img/studio_loaded.yaml --chart activations --screenshot $img/studio_loaded_activations.png
shot 1280x720 --scenario $img/studio_loaded.yaml --colour moment_arm --colour-about GH.z --screenshot $img/studio_moment_arms.png
shot 1280x720 --scenario $img/studio_loaded.yaml --chart max_torque --chart-joint UH --colour max_torque --colour-about UH \
  --screenshot $img/studio_max_torque.png
shot 1280x720 --scenario $img/studio_shoulder.yaml --select infraspinatus --chart activations --screenshot $img/studio_selected.png
shot 1280x720 --scenario $img/studio_loaded.yaml --torque UH=80 --chart activations --screenshot $img/studio_infeasible.png
shot 1280x720 --scenario $img/studio_joint_loads.yaml --screenshot $img/studio_joint_loads.png
shot 1280x720 --scenario $img/studio_unstable.yaml --chart activations --screenshot $img/studio_unstable.png
# Playback: a `sinew run` result of the example motion, shown at frame 71 of 101.
result=$build/arm_raise.sto  # (the panel names it)
"$build/cli/sinew" run --motion examples/arm_raise.mot --hand-load examples/arm_raise_hand_load.csv --out "$result" >/dev/null
shot 1600x900 --width 1600 --height 900 --scenario $img/studio_motion.yaml --motion examples/arm_raise.mot --result "$result" \
  --frame 70 --chart activations --select serratus_anterior_lower --screenshot $img/studio_playback.png
