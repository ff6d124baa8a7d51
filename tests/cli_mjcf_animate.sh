#!/bin/sh
# MJCF import and `whip animate` at the command line (run by ctest with the whip
# binary and tests/data): the authors' file loads with one warning line about
# its contacts (--strict: exit 2), bad MJCF exits 2 naming the element, the
# trajectory carries every joint angle, and the --steady GIF (and MP4 when ffmpeg is
# present) has duration x slow x fps frames (Pillow, ffprobe); without --steady the
# fast phase adds frames; an existing --out is refused without --force.
whip="$1"
data="$2"
python=/usr/bin/python3
[ -x "$python" ] || python=python3
fail() { echo "FAIL: $*" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

"$whip" info --model "$data/1_2D_model_w_N10.xml" >"$dir/info" 2>"$dir/err" || fail "info on N10: exit $?"
[ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "contacts dropped" "$dir/err" || fail "N10 warning: '$(cat "$dir/err")'"
"$whip" info --model "$data/1_2D_model_w_N10.xml" --strict >/dev/null 2>"$dir/err"
rc=$?
[ $rc -eq 2 ] && grep -q "contacts dropped" "$dir/err" || fail "--strict: exit $rc, '$(cat "$dir/err")'"

printf '<mujoco><worldbody><body name="b"><joint name="s" type="slide"/></body></worldbody></mujoco>\n' >"$dir/slide.xml"
"$whip" info --model "$dir/slide.xml" >/dev/null 2>"$dir/err"
rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q '<joint name="s">: joint type "slide"' "$dir/err" ||
  fail "slide joint: exit $rc, '$(cat "$dir/err")'"
printf '<mujoco><worldbody>\n<body name="b">\n</mujoco>\n' >"$dir/broken.xml"
"$whip" info --model "$dir/broken.xml" >/dev/null 2>"$dir/err"
rc=$?
[ $rc -eq 2 ] && grep -q "malformed XML" "$dir/err" || fail "malformed XML: exit $rc, '$(cat "$dir/err")'"

# Round trip at the command line: export, import, the same L*.
"$whip" export-mjcf --whip short --arm planar --out "$dir/short.xml" >/dev/null || fail "export-mjcf"
p=-1.312,1.670,1.565,0.000,0.667
a=$("$whip" evaluate --task planar --whip short --params=$p --duration 1.5 --json 2>&1) || fail "evaluate preset: $a"
b=$("$whip" evaluate --task planar --model "$dir/short.xml" --params=$p --duration 1.5 --json 2>&1) || fail "evaluate xml: $b"
La=$(printf '%s' "$a" | sed -n 's/.*"L_star":\([0-9.eE+-]*\).*/\1/p')
Lb=$(printf '%s' "$b" | sed -n 's/.*"L_star":\([0-9.eE+-]*\).*/\1/p')
[ -n "$La" ] && [ "$La" = "$Lb" ] || fail "round trip L*: preset '$La', imported '$Lb'"

# The authors' N10 at the table 7.3 optimum, 1.5 s, and its movie.
"$whip" evaluate --task planar --model "$data/1_2D_model_w_N10.xml" --params=$p --duration 1.5 \
  --out "$dir/traj.csv" --sample-rate 100 >/dev/null 2>&1 || fail "evaluate N10 trajectory"
grep -v "^#" "$dir/traj.csv" | head -1 | grep -q ",target_x,target_y,target_z,q_1,q_2,.*,q_12$" || fail "trajectory header: $(head -1 "$dir/traj.csv")"
"$whip" animate "$dir/traj.csv" --out "$dir/movie.gif" --fps 10 --slow 2 --steady --frame "$dir/frame.png" >/dev/null ||
  fail "animate gif"
[ -s "$dir/frame.png" ] || fail "no frame PNG"
frames=$("$python" -c 'import sys; from PIL import Image; print(Image.open(sys.argv[1]).n_frames)' "$dir/movie.gif")
[ "$frames" = 30 ] || fail "GIF frames $frames, expected 1.5 s x 2 x 10 fps = 30"
# Without --steady the fast phase is slowed further: more frames than the steady movie's.
"$whip" animate "$dir/traj.csv" --out "$dir/slowed.gif" --fps 10 --slow 2 >/dev/null || fail "animate slowed gif"
slowed=$("$python" -c 'import sys; from PIL import Image; print(Image.open(sys.argv[1]).n_frames)' "$dir/slowed.gif")
[ "$slowed" -gt 30 ] || fail "slowed GIF frames $slowed, expected more than the steady 30"
# The frame schedule (apps/plots/animate.py): the t* sample is shown exactly, steady or slowed, and the
# steady schedule has duration x slow x fps frames.
PYTHONPATH="$data/../../apps/plots" "$python" - "$dir/traj.csv" <<'EOF' || fail "frame schedule"
import sys
import numpy as np
from animate import frame_schedule
from whip_trajectory import Trajectory, closest_approach, target_point
from whip_viewer import tip_speed
traj = Trajectory(sys.argv[1])
k_star = closest_approach(traj, target_point(traj))[0]
v = tip_speed(traj)
steady, f1 = frame_schedule(traj.t, v, 2, 10, None, k_star)
slowed, f2 = frame_schedule(traj.t, v, 2, 10, 0.05, k_star)
assert k_star in steady and k_star in slowed, (k_star, steady, slowed)
assert len(steady) == 30 and np.all(f1 == 1), (len(steady), f1.max())
assert len(slowed) > 30 and f2.max() > 1.5, (len(slowed), f2.max())
print(f"frame schedule: t* sample {k_star} shown; slowed up to {2 * f2.max():.0f}x in {len(slowed)} frames")
EOF
"$whip" animate "$dir/traj.csv" --out "$dir/movie.gif" --fps 10 >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "already exists: expected --force" "$dir/err" || fail "existing --out: '$(cat "$dir/err")'"
"$whip" animate "$dir/traj.csv" --out "$dir/movie.gif" --fps 10 --slow 2 --steady --force >/dev/null || fail "--force"
if command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null; then
  "$whip" animate "$dir/traj.csv" --out "$dir/movie.mp4" --fps 10 --steady >/dev/null || fail "animate mp4"
  n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$dir/movie.mp4")
  [ "$n" = 15 ] || fail "MP4 frames $n, expected 1.5 s x 10 fps = 15"
else
  echo "ffmpeg not found: the MP4 check is skipped (GIF checked)"
fi
# Spatial: the authors' T1 file, its target from the file, a 3-D movie.
"$whip" evaluate --task spatial --model "$data/1_3D_model_w_N25_T1.xml" --params thesis --duration 0.4 \
  --out "$dir/spatial.csv" --sample-rate 100 >/dev/null 2>&1 || fail "evaluate T1 trajectory"
grep -v "^#" "$dir/spatial.csv" | head -1 | grep -q ",theta_4,.*,q_54$" || fail "spatial header: $(head -1 "$dir/spatial.csv")"
"$whip" animate "$dir/spatial.csv" --out "$dir/spatial.gif" --fps 10 --steady >/dev/null || fail "animate spatial"
frames=$("$python" -c 'import sys; from PIL import Image; print(Image.open(sys.argv[1]).n_frames)' "$dir/spatial.gif")
[ "$frames" = 4 ] || fail "spatial GIF frames $frames, expected 0.4 s x 10 fps = 4"
"$whip" animate "$dir/traj.csv" --out "$dir/movie.avi" >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "expected FILE.gif, FILE.mp4 or FILE.html" "$dir/err" || fail "--out .avi: '$(cat "$dir/err")'"
"$whip" animate "$dir/traj.csv" --out "$dir/m.gif" --slow 0 >/dev/null 2>"$dir/err"
[ $? -eq 2 ] || fail "--slow 0 accepted"
echo "cli_mjcf_animate: ok"
