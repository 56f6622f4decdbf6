#!/bin/sh
# The installed module works without the source tree: install into a scratch prefix, copy the
# prefix elsewhere and delete the original, hide the source and build trees (a private mount
# namespace with an empty tmpfs over them), then import, read raptor.kinova and plan.
#   installed_module.sh CMAKE BUILD_DIR SOURCE_DIR PYTHON SITE_PACKAGES_RELATIVE
# Exit code 77 (ctest: skipped) when no mount namespace can be made (not root, no unshare).
set -eu
cmake=$1 build=$2 source=$3 python=$4 site=$5
scratch=$(mktemp -d /tmp/raptor-install.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
"$cmake" --install "$build" --prefix "$scratch/first" > /dev/null
cp -a "$scratch/first" "$scratch/moved"
rm -rf "$scratch/first"
if ! unshare -m true 2> /dev/null; then
    echo "cannot hide the source tree here (unshare -m needs root): skipped"
    exit 77
fi
cd /
unshare -m sh -c '
    set -eu
    mount -t tmpfs none "$1"
    [ -d "$2" ] && mount -t tmpfs none "$2"
    shift 2
    PYTHONPATH="$1" RAPTOR_ROBOTS_DIR= "$2" - "$3" <<PY
import os, sys
import raptor
prefix = sys.argv[1]
print("version", raptor.__version__, "licence", raptor.__license__)
assert raptor.kinova.urdf.startswith(prefix), raptor.kinova.urdf
assert raptor.robots_directory().startswith(prefix), raptor.robots_directory()
assert os.path.exists(os.path.join(os.path.dirname(raptor.__file__), "LICENSE"))
model = raptor.Model.from_urdf(raptor.kinova.urdf)
scene = raptor.kinova.default_scene()
result = raptor.plan({
    "robot": {"urdf": "ROBOTS/kinova-gen3/gen3.urdf", "end_effector": "end_effector_link"},
    "trajectory": {"type": "armour", "duration": scene.T, "instances": 8},
    "start": {"q": scene.q0, "q_d": scene.q_d0, "q_dd": scene.q_dd0},
    "goal": {"q": scene.q_goal},
    "limits": {"position_lower": raptor.kinova.joint_limits_lower,
               "position_upper": raptor.kinova.joint_limits_upper,
               "velocity": raptor.kinova.velocity_limits,
               "torque": raptor.kinova.torque_limits},
    "collision_spheres": {"radius": 0.06, "spacing": 0.08},
})
print("installed module:", raptor.__file__, model.nv, len(raptor.kinova.collision_spheres()),
      "spheres, plan", result.status, "fine grid ok", result.fine_grid.ok)
assert result.success and result.fine_grid.ok
PY
' sh "$source" "$build" "$scratch/moved/$site" "$python" "$scratch/moved"
