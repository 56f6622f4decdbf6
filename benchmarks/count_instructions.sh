#!/usr/bin/env bash
# Instructions per call of each single-configuration algorithm on the Kinova Gen3, counted with
# callgrind (repeatable, unlike timings on a shared machine). Each algorithm runs twice, with
# ITER1 and ITER2 calls; per call = (I(ITER2) - I(ITER1)) / (ITER2 - ITER1).
#
#   benchmarks/count_instructions.sh [BUILD_DIR]      (default: build)
#   SOLVES=1 benchmarks/count_instructions.sh build   also the full solves (several minutes)
set -euo pipefail
build=${1:-build}
exe="$build/benchmarks/raptor_instruction_counts"
ITER1=${ITER1:-200}
ITER2=${ITER2:-1200}
if ! command -v valgrind > /dev/null; then
  echo "valgrind is not installed (apt-get install valgrind)" >&2
  exit 1
fi
count() {
  local out
  out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$exe" "$1" "$2" 2>&1 | grep -E "Collected" | awk '{print $4}' | tr -d ,)
  echo "$out"
}
printf "%-40s %14s\n" "algorithm" "instructions/call"
for algorithm in rnea interval_rnea interval_rnea_point rnea_derivatives rnea_weighted_hessian rnea_second_order_tensors frame_jacobian frame_hessian; do
  i1=$(count "$algorithm" "$ITER1")
  i2=$(count "$algorithm" "$ITER2")
  printf "%-40s %14d\n" "$algorithm" $(( (i2 - i1) / (ITER2 - ITER1) ))
done
# Trajectory level (N = 16): each call costs about a thousand single-state calls, so fewer runs.
T1=${TRAJ_ITER1:-4}
T2=${TRAJ_ITER2:-24}
for algorithm in inverse_dynamics_weighted_hessian_n16 inverse_dynamics_hessian_n16; do
  i1=$(count "$algorithm" "$T1")
  i2=$(count "$algorithm" "$T2")
  printf "%-40s %14d\n" "$algorithm" $(( (i2 - i1) / (T2 - T1) ))
done
# The Kinova trajectory problem's constraint blocks (values, Jacobian, weighted Hessian), when
# the examples are built: JointLimits, VelocityLimits, TorqueLimits, CollisionAvoidance.
if "$exe" block_0 1 > /dev/null 2>&1; then
  B1=${BLOCK_ITER1:-10}
  B2=${BLOCK_ITER2:-60}
  for block in 0 1 2 3; do
    i1=$(count "block_$block" "$B1")
    i2=$(count "block_$block" "$B2")
    printf "%-40s %14d\n" "block_$block" $(( (i2 - i1) / (B2 - B1) ))
  done
  # Full solves of each Kinova example, Ipopt included (one and two solves).
  if [ "${SOLVES:-0}" = "1" ]; then
    for problem in armour inverse_kinematics minimum_torque polynomial; do
      i1=$(count "solve_$problem" 1)
      i2=$(count "solve_$problem" 2)
      printf "%-40s %14d\n" "solve_$problem" $(( i2 - i1 ))
    done
  fi
fi
