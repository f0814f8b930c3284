#!/usr/bin/env bash
# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Tests of the command-line tool, one case per ctest test:
#   test_tool.sh CASE TOOL WORK_DIRECTORY
# The case "demo" runs the demo in WORK_DIRECTORY/demo; the other cases use the key-frames it
# wrote there. Each case works in WORK_DIRECTORY/CASE, emptied first. Only bash and python3.
set -u
case_name=$1
tool=$2
work=$3
demo_dir=$work/demo/isometric_interpolation_demo
k0=$demo_dir/key_frame_0.off
k1=$demo_dir/key_frame_1.off

dir=$work/$case_name
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir" || exit 1

failures=0
fail() { echo "FAIL [$case_name]: $*" >&2; failures=$((failures + 1)); }

# run ARGS...: runs the tool; sets $status, stdout in out.txt, stderr in err.txt.
run() {
  last="isometric_interpolation $*"
  "$tool" "$@" >out.txt 2>err.txt
  status=$?
}
expect_status() {
  [ "$status" -eq "$1" ] || { fail "exit status $status, expected $1: $last"; sed 's/^/  stderr: /' err.txt >&2; }
}
# expect_error WORD...: exit status 2, stderr starts with "error:" and names every WORD.
expect_error() {
  expect_status 2
  head -c 6 err.txt | grep -q '^error:' || fail "stderr does not start with 'error:': $last"
  for word in "$@"; do
    grep -qF -- "$word" err.txt || fail "the message does not name '$word': $last: $(cat err.txt)"
  done
}
# expect_only NAME...: nothing in the directory but the captured streams and the NAMEs.
expect_only() {
  local f keep extra=""
  for f in $(ls -A); do
    keep=0
    for name in out.txt err.txt "$@"; do [ "$f" = "$name" ] && keep=1; done
    [ "$keep" -eq 1 ] || extra="$extra $f"
  done
  [ -z "$extra" ] || fail "files left behind:$extra: $last"
}
# same_shape A.off B.off TOLERANCE: both files have the same words, the numbers equal up to TOLERANCE.
same_shape() {
  python3 - "$@" <<'EOF'
import sys
a = open(sys.argv[1]).read().split()
b = open(sys.argv[2]).read().split()
assert len(a) == len(b)
d = max((abs(float(x) - float(y)) for x, y in zip(a[1:], b[1:])), default=0)
assert d < float(sys.argv[3]), d
EOF
}
# json_check FILE EXPRESSION...: every Python EXPRESSION on the parsed JSON `r` is true (one run).
json_check() {
  local file=$1
  shift
  python3 - "$file" "$@" >py_err.txt 2>&1 <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
for expression in sys.argv[2:]:
    try:
        ok = eval(expression)
    except Exception:
        ok = False
    if not ok:
        print(expression)
EOF
  [ -s py_err.txt ] && fail "JSON checks on $file failed: $(tr '\n' ';' <py_err.txt)"
  rm -f py_err.txt
}

case "$case_name" in
demo)
  run
  expect_status 0
  for f in key_frame_0.off key_frame_1.off preview.svg report.json frame_0000.off frame_0006.off; do
    [ -s "$demo_dir/$f" ] || fail "the demo did not write $f"
  done
  [ -e "$demo_dir/frame_0007.off" ] && fail "the demo wrote more than 7 frames"
  grep -q "vertex LERP" out.txt || fail "the summary does not compare with vertex LERP"
  grep -q "isometric_interpolation_demo/preview.svg" out.txt || fail "the summary does not say where the preview is"
  python3 -m json.tool "$demo_dir/report.json" >/dev/null || fail "report.json does not parse"
  # The point of the demo: at t = 0.5 the method keeps the lengths, LERP does not.
  json_check "$demo_dir/report.json" "r['shapes'][3]['time'] == 0.5" \
    "r['shapes'][3]['method']['edge_length']['rms'] < 0.01" "r['shapes'][3]['lerp']['edge_length']['rms'] > 0.1"
  ls "$demo_dir" | grep -q partial && fail "temporary files left in the demo directory"
  ;;
good_input)
  for ext in off obj ply stl; do
    run -t 0.25 -o "out.$ext" "$k0" "$k1"
    expect_status 0
    [ -s "out.$ext" ] || fail "out.$ext not written"
  done
  # The OFF output has the key-frames' vertices and faces.
  run -o again.off "$k0" "$k1"
  expect_status 0
  [ "$(sed -n 2p again.off | awk '{print $1, $2}')" = "$(sed -n 2p "$k0" | awk '{print $1, $2}')" ] ||
    fail "the output does not have the key-frames' counts of vertices and faces"
  # The written shape is itself a valid key-frame for the tool.
  run -t 0.5 -o twice.off again.off "$k1"
  expect_status 0
  ;;
weights)
  run -w 0.5,0.5 -o mid.off "$k0" "$k1"
  expect_status 0
  run -t 0.5 -o mid_t.off "$k0" "$k1"
  expect_status 0
  cmp -s mid.off mid_t.off || fail "-w 0.5,0.5 and -t 0.5 differ"
  run -w 1.5,-0.5 -o extrapolated.off "$k0" "$k1" # extrapolation
  expect_status 0
  [ -s extrapolated.off ] || fail "extrapolated.off not written"
  run --weights=-0.5,1.5 -o extrapolated2.off "$k0" "$k1"
  expect_status 0
  ;;
missing_file)
  run -o out.off "$k0" no_such_file.off
  expect_error no_such_file.off "cannot open"
  expect_only
  ;;
empty_file)
  : >empty.off
  run -o out.off "$k0" empty.off
  expect_error empty.off empty
  expect_only empty.off
  ;;
non_mesh_file)
  echo "this is not a mesh" >text.off
  run -o out.off text.off "$k1"
  expect_error "text.off: " # the reader's own wording of the problem follows the name
  expect_only text.off
  ;;
mismatched_connectivity)
  printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' >tetrahedron.off
  run -o out.off "$k0" tetrahedron.off
  expect_error tetrahedron.off connectivity key_frame_0.off
  # key_frame_1.off with the same counts but the diagonal of two faces flipped (a valid mesh
  # with other face lists), and key_frame_1.off without face 7: the message names the
  # key-frame and the first differing face.
  python3 - "$k1" <<'EOF'
import sys
lines = [l for l in open(sys.argv[1]).read().split('\n') if l.strip()]
nv, nf = (int(x) for x in lines[1].split()[:2])
faces = [[int(i) for i in l.split()[1:4]] for l in lines[2 + nv:2 + nv + nf]]
edges = set(frozenset((f[c], f[(c + 1) % 3])) for f in faces for c in range(3))
def flipped():
    for a in range(nf):
        for c in range(3):
            u, v, x = faces[a][c], faces[a][(c + 1) % 3], faces[a][(c + 2) % 3]
            for b in range(a + 1, nf):
                g = faces[b]
                for k in range(3):
                    if (g[k], g[(k + 1) % 3]) == (v, u):
                        w = g[(k + 2) % 3]
                        if frozenset((x, w)) not in edges:
                            return a, b, [u, w, x], [w, v, x]
a, b, fa, fb = flipped()
other = list(faces)
other[a], other[b] = fa, fb
text = lambda fs: ['3 %d %d %d' % tuple(f) for f in fs]
open('flipped_faces.off', 'w').write('\n'.join(lines[:2 + nv] + text(other)) + '\n')
open('first_differing_face.txt', 'w').write('face %d' % a)
missing = ['OFF', '%d %d 0' % (nv, nf - 1)] + lines[2:2 + nv] + text(faces[:7] + faces[8:])
open('missing_face.off', 'w').write('\n'.join(missing) + '\n')
EOF
  run -o out.off "$k0" flipped_faces.off
  expect_error flipped_faces.off "key-frame 1" "$(cat first_differing_face.txt)" connectivity key_frame_0.off
  run -o out.off "$k0" "$k1" missing_face.off
  expect_error missing_face.off "key-frame 2" "face 7" "1311 faces"
  expect_only tetrahedron.off flipped_faces.off first_differing_face.txt missing_face.off
  ;;
truncated_file)
  # key_frame_1.off cut in the middle of its vertex list, and in the middle of a face line.
  python3 - "$k1" <<'EOF'
import sys
lines = [l for l in open(sys.argv[1]).read().split('\n') if l.strip()]
nv, nf = (int(x) for x in lines[1].split()[:2])
open('cut_in_vertices.off', 'w').write('\n'.join(lines[:2 + nv // 2]) + '\n')
open('cut_in_a_face.off', 'w').write('\n'.join(lines[:2 + nv + nf // 2]) + '\n' + lines[2 + nv + nf // 2].split()[0] + ' 1')
EOF
  run -o out.off "$k0" cut_in_vertices.off
  expect_error cut_in_vertices.off truncated
  run -o out.off "$k0" cut_in_a_face.off
  expect_error cut_in_a_face.off "face 656" "lists only 1"
  expect_only cut_in_vertices.off cut_in_a_face.off
  ;;
isolated_vertex)
  # Both key-frames with a vertex in no face inserted as vertex 3 (the later indices shift): it
  # is kept, it keeps its place in the output's numbering, and it is the blend of its positions.
  python3 - "$k0" "$k1" <<'EOF'
import sys
def insert(source, target, point):
    lines = [l for l in open(source).read().split('\n') if l.strip()]
    nv, nf = (int(x) for x in lines[1].split()[:2])
    faces = []
    for line in lines[2 + nv:2 + nv + nf]:
        w = line.split()
        faces.append(' '.join([w[0]] + [str(int(i) + (int(i) >= 3)) for i in w[1:]]))
    vertices = lines[2:2 + nv]
    out = ['OFF', '%d %d 0' % (nv + 1, nf)] + vertices[:3] + [point] + vertices[3:] + faces
    open(target, 'w').write('\n'.join(out) + '\n')
insert(sys.argv[1], 'a.off', '2 3 4')
insert(sys.argv[2], 'b.off', '-1 0.5 8')
EOF
  run -t 0.25 -o with.off a.off b.off
  expect_status 0
  run -t 0.25 -o without.off "$k0" "$k1"
  expect_status 0
  python3 - >py_err.txt 2>&1 <<'EOF' || fail "the isolated vertex is not carried through: $(cat py_err.txt)"
def read(name):
    lines = [l for l in open(name).read().split('\n') if l.strip()]
    nv, nf = (int(x) for x in lines[1].split()[:2])
    return [[float(x) for x in l.split()[:3]] for l in lines[2:2 + nv]], nf
with_isolated, nf_with = read('with.off')
without, nf_without = read('without.off')
assert len(with_isolated) == len(without) + 1, (len(with_isolated), len(without))
assert nf_with == nf_without, (nf_with, nf_without)
expected = [0.75 * a + 0.25 * b for a, b in zip([2, 3, 4], [-1, 0.5, 8])]
assert max(abs(x - y) for x, y in zip(with_isolated[3], expected)) < 1e-12, (with_isolated[3], expected)
others = with_isolated[:3] + with_isolated[4:]
d = max(abs(x - y) for p, q in zip(others, without) for x, y in zip(p, q))
assert d < 1e-9, d
EOF
  rm -f py_err.txt
  ;;
bad_option_values)
  run --curve quadratic "$k0" "$k1" -o out.off
  expect_error --curve quadratic
  run --phi sometimes "$k0" "$k1" -o out.off
  expect_error --phi
  run --placement here "$k0" "$k1" -o out.off
  expect_error --placement
  run -t abc "$k0" "$k1" -o out.off
  expect_error -t abc
  run -t inf "$k0" "$k1" -o out.off
  expect_error -t inf
  run -n 1 "$k0" "$k1" -o seq
  expect_error -n
  run --refine -3 "$k0" "$k1" -o out.off
  expect_error --refine
  run --solver magic "$k0" "$k1" -o out.off
  expect_error --solver magic ldlt
  run --frobnicate "$k0" "$k1" -o out.off
  expect_error --frobnicate
  run -t 0.5 -n 3 "$k0" "$k1" -o out.off
  expect_error exclude
  run -t
  expect_error -t
  run -o out.xyz "$k0" "$k1"
  expect_error out.xyz format
  run --preview picture.png "$k0" "$k1"
  expect_error picture.png svg
  run "$k0"
  expect_error key_frame_0.off "at least two"
  run "$k0" "$k1"
  expect_error "nothing to write"
  expect_only
  ;;
wrong_number_of_weights)
  run -w 0.2,0.3,0.5 -o out.off "$k0" "$k1"
  expect_error --weights "3 weights" "2 key-frames"
  run -w 0.2,0.3 -o out.off "$k0" "$k1"
  expect_error --weights "sum"
  expect_only
  ;;
missing_output_directory)
  run -o no_such_directory/out.off "$k0" "$k1"
  expect_error no_such_directory
  run -n 3 -o no_such_directory/deeper "$k0" "$k1"
  expect_error no_such_directory
  run --report no_such_directory/r.json "$k0" "$k1"
  expect_error no_such_directory
  run --preview no_such_directory/p.svg -o out.off "$k0" "$k1"
  expect_error no_such_directory
  mkdir a_directory
  run -o a_directory "$k0" "$k1"
  expect_error a_directory directory
  expect_only a_directory
  [ -z "$(ls -A a_directory)" ] || fail "something was written into a_directory"
  ;;
read_only_output_directory)
  # The tests run as root, whom file modes do not stop: the read-only places are the kernel's.
  # /proc creates no file, not even for root; /proc/sys is mounted read-only in containers.
  # The outputs are checked before the key-frames are read, so the missing key-frame given
  # with them must not be what is reported.
  for out in /proc/isi_interpolation_out.off /proc/sys/isi_interpolation_out.off; do
    run -o "$out" "$k0" no_such_key_frame.off
    expect_error "$out"
    grep -q no_such_key_frame err.txt && fail "the key-frames were read before the output was checked: $last"
    run -o "$out" "$k0" "$k1"
    expect_error "$out"
    [ -e "$out" ] && fail "$out was written: $last"
  done
  run --report /proc/isi_interpolation_report.json "$k0" no_such_key_frame.off
  expect_error /proc/isi_interpolation_report.json
  run --preview /proc/isi_interpolation_preview.svg -o out.off "$k0" no_such_key_frame.off
  expect_error /proc/isi_interpolation_preview.svg
  run -n 3 -o /proc/isi_interpolation_sequence "$k0" no_such_key_frame.off
  expect_error /proc/isi_interpolation_sequence
  [ -e /proc/isi_interpolation_sequence ] && fail "the sequence directory was created: $last"
  expect_only
  ;;
no_partial_output)
  # A failure after the output checks (bad second key-frame): no file, no temporary, and an
  # existing output keeps its content.
  echo "previous content" >out.off
  printf 'OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n' >bad.off
  run -o out.off "$k0" bad.off
  expect_error bad.off
  [ "$(cat out.off)" = "previous content" ] || fail "the existing output was changed by a failed run"
  run -n 4 -o sequence "$k0" bad.off
  expect_error bad.off
  [ -e sequence ] && fail "a failed run created the output directory"
  # A key-frame that reads but fails in the interpolation (vertex 1 moved onto vertex 0).
  python3 - "$k1" <<'EOF'
import sys
lines = open(sys.argv[1]).read().split('\n')
first = next(i for i in range(2, len(lines)) if lines[i].strip())
lines[first + 1] = lines[first]
open('degenerate.off', 'w').write('\n'.join(lines))
EOF
  run -n 4 -o sequence --report r.json --preview p.svg "$k0" degenerate.off
  expect_error degenerate.off "zero area"
  run -o out.off "$k0" degenerate.off
  expect_error degenerate.off "zero area"
  [ "$(cat out.off)" = "previous content" ] || fail "the existing output was changed by a failed run"
  expect_only out.off bad.off degenerate.off
  ;;
report)
  run -t 0.3 -o out.off --report report.json "$k0" "$k1"
  expect_status 0
  python3 -m json.tool report.json >/dev/null || fail "report.json does not parse"
  json_check report.json "r['shapes'][0]['time'] == 0.3" "abs(sum(r['shapes'][0]['weights']) - 1) < 1e-12" \
    "set(r['shapes'][0]['method']['edge_length']) == {'mean', 'rms', 'max'}" \
    "set(r['shapes'][0]['method']['dihedral']) == {'mean', 'max'}" \
    "set(r['shapes'][0]['lerp']['edge_length']) == {'mean', 'rms', 'max'}" \
    "r['shapes'][0]['lerp']['edge_length']['rms'] > r['shapes'][0]['method']['edge_length']['rms']" \
    "r['shapes'][0]['clamped_faces'] == 0" "r['shapes'][0]['file'] == 'out.off'" \
    "isinstance(r['shapes'][0]['frame_solver_iterations'], int)" \
    "'blend' in r['shapes'][0]['timings'] and 'total' in r['timings']" \
    "r['mesh']['faces'] == 1312" "r['options']['solver'] == 'ldlt'" "len(r['key_frames']) == 2"
  # Weights instead of a time; the report on standard output.
  run -w 1.5,-0.5 --report - "$k0" "$k1"
  expect_status 0
  json_check out.txt "r['shapes'][0]['time'] is None and r['shapes'][0]['weights'] == [1.5, -0.5]" \
    "r['shapes'][0]['file'] is None"
  ;;
frames)
  run -n 5 -o sequence "$k0" "$k1" --report r.json
  expect_status 0
  [ "$(ls sequence | wc -l)" -eq 5 ] || fail "-n 5 wrote $(ls sequence | wc -l) files"
  for i in 0 1 2 3 4; do [ -s "sequence/frame_000$i.off" ] || fail "sequence/frame_000$i.off missing"; done
  json_check r.json "[s['time'] for s in r['shapes']] == [0, 0.25, 0.5, 0.75, 1]"
  run -n 3 --format ply -o sequence_ply "$k0" "$k1"
  expect_status 0
  [ "$(ls sequence_ply)" = "$(printf 'frame_0000.ply\nframe_0001.ply\nframe_0002.ply')" ] || fail "--format ply: $(ls sequence_ply)"
  # Three key-frames: N shapes over [0, 2].
  run -n 5 --curve cubic --report r3.json "$k0" "$k1" "$k0"
  expect_status 0
  json_check r3.json "[s['time'] for s in r['shapes']] == [0, 0.5, 1, 1.5, 2]"
  ;;
preview)
  run -t 0.5 --preview p.svg "$k0" "$k1"
  expect_status 0
  head -c 4 p.svg | grep -q '<svg' || fail "p.svg is not an SVG"
  grep -q 'LERP' p.svg || fail "the preview has no LERP panel"
  [ "$(grep -c '<polygon' p.svg)" -gt 1000 ] || fail "the preview has too few faces"
  python3 -c "import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])" p.svg || fail "p.svg is not well-formed XML"
  run -n 20 --preview many.svg "$k0" "$k1"
  expect_status 0
  [ "$(grep -c 'LERP t' many.svg)" -le 9 ] || fail "the preview of 20 shapes has more than 9 columns"
  ;;
quiet_and_progress)
  # stderr is a file here, not a terminal: no progress, only the one-line summary.
  run -n 4 -o seq "$k0" "$k1"
  expect_status 0
  grep -q 'shape 1/4' err.txt && fail "progress printed although stderr is not a terminal"
  [ "$(wc -l <err.txt)" -eq 1 ] || fail "expected a one-line summary on stderr, got: $(cat err.txt)"
  run -q -n 4 -o seq2 "$k0" "$k1"
  expect_status 0
  [ -s err.txt ] && fail "--quiet still printed: $(cat err.txt)"
  [ -s out.txt ] && fail "--quiet still printed on stdout: $(cat out.txt)"
  ;;
version_and_help)
  run --version
  expect_status 0
  grep -q '^isometric_interpolation [0-9]' out.txt || fail "--version: $(cat out.txt)"
  run --help
  expect_status 0
  for word in usage: --time --weights --frames --output --curve --phi --placement --refine --solver --report \
              --no-self-intersections --preview --quiet --format; do
    grep -qF -- "$word" out.txt || fail "--help does not mention $word"
  done
  run -h
  expect_status 0
  ;;
solvers)
  # Every solver the build lists gives the same shape.
  run --version
  solvers=$(sed 's/.*solvers: \(.*\))/\1/' out.txt | tr -d ',')
  for s in $solvers; do
    run --solver "$s" -o "$s.off" --report "$s.json" "$k0" "$k1"
    expect_status 0
  done
  for s in $solvers; do
    same_shape ldlt.off "$s.off" 1e-8 || fail "--solver $s differs from ldlt"
  done
  run --refine 2 --placement anchor --phi blended -o options.off "$k0" "$k1"
  expect_status 0
  ;;
frame_solvers)
  # Conjugate gradients (the default) and the direct frame solve give the same shape.
  run -o cg.off --report cg.json "$k0" "$k1"
  expect_status 0
  run --frame-solver direct -o direct.off --report direct.json "$k0" "$k1"
  expect_status 0
  same_shape cg.off direct.off 1e-6 || fail "--frame-solver direct differs from cg"
  python3 -c "import json; r=json.load(open('direct.json')); assert r['options']['frame_solver']=='direct'; assert r['shapes'][0]['frame_solver_iterations']==0" \
    || fail "the report of --frame-solver direct is wrong"
  run --frame-solver gauss "$k0" "$k1" -o x.off
  expect_error --frame-solver gauss
  ;;
polish)
  # The polish lowers the energy and the edge-length error, and reports its iterations.
  run -o linear.off --report linear.json "$k0" "$k1"
  expect_status 0
  run --polish --polish-iterations 5 --bending-weight 1e-3 -o polished.off --report polished.json "$k0" "$k1"
  expect_status 0
  python3 - <<'EOF' || fail "the polish did not lower the error or its report is wrong"
import json
lin = json.load(open('linear.json'))['shapes'][0]
pol = json.load(open('polished.json'))
s = pol['shapes'][0]
assert pol['options']['polish'] is True and pol['options']['polish_iterations'] == 5
assert 1 <= s['polish']['iterations'] <= 5, s['polish']
assert s['polish']['final_energy'] <= s['polish']['initial_energy'], s['polish']
assert s['polish']['factorizations'] >= s['polish']['iterations'], s['polish']
assert s['polish']['solver_choice'], s['polish']
assert lin['polish'] == {'iterations': 0, 'factorizations': 0, 'solver_choice': '', 'initial_energy': 0,
                         'final_energy': 0}, lin['polish']
assert s['method']['edge_length']['rms'] <= lin['method']['edge_length']['rms'], (s['method'], lin['method'])
EOF
  run --bending-weight -1 "$k0" "$k1" -o x.off
  expect_error --bending-weight
  ;;
demo_options)
  # The demo with its own directory and number of frames.
  run -q -n 3 -o my_demo
  expect_status 0
  [ "$(ls my_demo | grep -c '^frame_')" -eq 3 ] || fail "demo -n 3 wrote $(ls my_demo | grep -c '^frame_') frames"
  [ -s my_demo/preview.svg ] || fail "demo -o my_demo: no preview"
  run -t 0.5
  expect_error -t
  run -o no_such_directory/demo
  expect_error no_such_directory
  ;;
demo_next_step)
  # The last line of the demo's summary, typed as shown in a fresh directory with the demo's
  # key-frames as A.off and B.off: -o DIR makes DIR, and the preview goes into it.
  cp "$k0" A.off
  cp "$k1" B.off
  # The demo ran the tool by its path, which is on no PATH: the hint names that path.
  line=$(sed -n 's/^Your own key-frames: //p' "$work/demo/out.txt")
  read -r -a words <<<"$line"
  [ "${words[0]:-}" = "$tool" ] || fail "the demo's hint does not run the tool it was run by ($tool): '$line'"
  run "${words[@]:1}"
  expect_status 0
  for i in 0 1 2 3 4 5 6; do [ -s "DIR/frame_000$i.off" ] || fail "DIR/frame_000$i.off missing: $last"; done
  [ -s DIR/preview.svg ] || fail "DIR/preview.svg missing: $last"
  # The same with the report in the new directory too.
  run "${words[@]:1}" --report DIR2/report.json -o DIR2
  expect_status 0
  [ -s DIR2/report.json ] && [ -s DIR2/frame_0006.off ] || fail "DIR2/report.json or the frames missing: $last"
  ls DIR DIR2 | grep -q partial && fail "temporary files left behind: $last"
  # A run that fails (a bad key-frame) leaves no directory behind.
  printf 'OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n' >bad.off
  run -n 7 -o DIR3 --preview DIR3/preview.svg --report DIR3/report.json A.off bad.off
  expect_error bad.off
  [ -e DIR3 ] && fail "a failed run left the directory DIR3: $last"
  expect_only A.off B.off bad.off DIR DIR2
  # Found on the PATH, the tool names itself; run by a relative path, it names that path.
  bin_dir=$(cd "$(dirname "$tool")" && pwd)
  mkdir path_run relative_run
  (cd path_run && PATH="$bin_dir:$PATH" isometric_interpolation >out.txt 2>err.txt) ||
    fail "the demo found on the PATH failed: $(cat path_run/err.txt)"
  grep -q '^Your own key-frames: isometric_interpolation -n 7 ' path_run/out.txt ||
    fail "the demo found on the PATH does not name the tool by its name: $(grep '^Your own' path_run/out.txt)"
  relative=$(python3 -c 'import os, sys; print(os.path.relpath(sys.argv[1]))' "$bin_dir/$(basename "$tool")")
  case $relative in */*) ;; *) relative=./$relative ;; esac
  (cd relative_run && PATH=/usr/bin:/bin "../$relative" >out.txt 2>err.txt) ||
    fail "the demo run by a relative path failed: $(cat relative_run/err.txt)"
  grep -qF "Your own key-frames: ../$relative -n 7 " relative_run/out.txt ||
    fail "the demo run by ../$relative does not name that path: $(grep '^Your own' relative_run/out.txt)"
  ;;
certificate)
  # Per shape, for the method and for vertex LERP: flipped faces and self-intersecting face
  # pairs. The demo's LERP folds the tube, and through itself, at t = 0.5; the method never does.
  run -n 7 --report r.json --preview p.svg "$k0" "$k1"
  expect_status 0
  json_check r.json "r['options']['self_intersections'] is True" \
    "all(type(s[m]['flipped_faces']) is int and type(s[m]['self_intersecting_face_pairs']) is int for s in r['shapes'] for m in ('method', 'lerp'))" \
    "all(s['method']['self_intersecting_face_pairs'] == 0 for s in r['shapes'])" \
    "all(s['method']['flipped_faces'] == 0 for s in r['shapes']) and r['shapes'][3]['lerp']['flipped_faces'] > 0" \
    "r['shapes'][3]['time'] == 0.5 and r['shapes'][3]['lerp']['self_intersecting_face_pairs'] > 0"
  pairs=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['shapes'][3]['lerp']['self_intersecting_face_pairs'])" r.json)
  grep -q ">self-intersects: $pairs face pairs<" p.svg || fail "the preview does not mark the LERP at t = 0.5 ($pairs face pairs)"
  # --no-self-intersections: the fields stay, with null; the flip counts do not change.
  run -n 7 --no-self-intersections --report r_off.json --preview p_off.svg "$k0" "$k1"
  expect_status 0
  python3 - >py_err.txt 2>&1 <<'EOF' || fail "--no-self-intersections: wrong report: $(cat py_err.txt)"
import json
on, off = json.load(open('r.json')), json.load(open('r_off.json'))
assert off['options']['self_intersections'] is False
for a, b in zip(on['shapes'], off['shapes']):
    for m in ('method', 'lerp'):
        assert b[m]['self_intersecting_face_pairs'] is None, b[m]
        assert b[m]['flipped_faces'] == a[m]['flipped_faces'], (a[m], b[m])
EOF
  rm -f py_err.txt
  grep -q 'self-intersects' p_off.svg && fail "the preview marks self-intersections it did not look for"
  ;;
painted_weights)
  # A weight field painted along the tube's length (the longest extent of key-frame 0): key-frame 0
  # on the first third, key-frame 1 on the last, a smooth step between; with comments.
  python3 - "$k0" <<'EOF'
import sys
lines = [l for l in open(sys.argv[1]).read().split('\n') if l.strip()]
nv = int(lines[1].split()[0])
points = [[float(x) for x in l.split()[:3]] for l in lines[2:2 + nv]]
axis = max(range(3), key=lambda a: max(p[a] for p in points) - min(p[a] for p in points))
lo, hi = min(p[axis] for p in points), max(p[axis] for p in points)
def step(x):
    s = min(max((x - lo) / (hi - lo) * 3 - 1, 0), 1)
    return s * s * (3 - 2 * s)
with open('w.txt', 'w') as f:
    f.write('# painted weights: key-frame 0, key-frame 1\n\n')
    for i, p in enumerate(points):
        s = step(p[axis])
        f.write('%.17g %.17g%s\n' % (1 - s, s, '   # vertex %d' % i if i % 100 == 0 else ''))
with open('uniform.txt', 'w') as f:
    f.write(''.join('0.5 0.5\n' for _ in points))
EOF
  run --vertex-weights w.txt -o painted.off --report r.json --preview p.svg "$k0" "$k1"
  expect_status 0
  [ -s painted.off ] || fail "painted.off not written"
  json_check r.json "len(r['shapes']) == 1 and r['shapes'][0]['weights'] is None" \
    "r['shapes'][0]['painted']['scale'] == 1" \
    "len(r['shapes'][0]['painted']['placement_weights']) == r['mesh']['components']" \
    "abs(sum(r['shapes'][0]['painted']['placement_weights'][0]) - 1) < 1e-12" \
    "0.2 < r['shapes'][0]['painted']['placement_weights'][0][1] < 0.8" \
    "r['shapes'][0]['method']['edge_length']['rms'] < r['shapes'][0]['lerp']['edge_length']['rms']"
  grep -q "weight of key-frame 1" p.svg || fail "the preview does not say what its colours are"
  # The same weight everywhere is the global blend, to the last digit written.
  run --vertex-weights uniform.txt -o uniform.off "$k0" "$k1"
  expect_status 0
  run -w 0.5,0.5 -o global.off "$k0" "$k1"
  expect_status 0
  cmp -s uniform.off global.off || fail "uniform painted weights 0.5 0.5 differ from -w 0.5,0.5"
  # -n: from key-frame 0 (s = 0) to the painted blend (s = 1).
  run -n 5 --vertex-weights w.txt -o seq --report seq.json --preview seq.svg "$k0" "$k1"
  expect_status 0
  { [ -s seq/frame_0004.off ] && [ ! -e seq/frame_0005.off ]; } || fail "-n 5 did not write 5 frames"
  same_shape seq/frame_0000.off "$k0" 1e-9 || fail "the sequence does not start at key-frame 0"
  cmp -s seq/frame_0004.off painted.off || fail "the sequence does not end at the painted blend"
  json_check seq.json "[s['painted']['scale'] for s in r['shapes']] == [0, 0.25, 0.5, 0.75, 1]" \
    "all(s['time'] is None and s['weights'] is None for s in r['shapes'])"
  ;;
reduced)
  # The interactive mode on the demo's key-frames: a sequence and a blend from the reduced model,
  # each shape checked against the full solve, the precomputation reported.
  run -n 9 --reduced-check --no-self-intersections -o seq --report r.json "$k0" "$k1"
  expect_status 0
  { [ -s seq/frame_0008.off ] && [ ! -e seq/frame_0009.off ]; } || fail "-n 9 --reduced did not write 9 frames"
  json_check r.json "r['reduced_model']['domain'] == 'time_curve'" \
    "3 <= r['reduced_model']['samples'] <= 30" "r['reduced_model']['modes'] >= 1" \
    "r['reduced_model']['reached_tolerance'] is True" "r['reduced_model']['precompute_seconds'] > 0" \
    "all(s['reduced_model']['used'] for s in r['shapes'])" \
    "all(s['reduced_model']['deviation']['max'] <= 5e-3 and s['reduced_model']['deviation']['rms'] <= 1e-3 for s in r['shapes'])" \
    "max(s['reduced_model']['deviation']['max'] for s in r['shapes']) > 0"
  grep -q "reduced model (time_curve)" err.txt || fail "no summary of the reduced model on stderr"
  run -w 0.3,0.7 --reduced -o blend.off --report w.json "$k0" "$k1"
  expect_status 0
  json_check w.json "r['reduced_model']['domain'] == 'convex_hull'" "r['shapes'][0]['reduced_model']['used'] is True" \
    "r['shapes'][0]['reduced_model']['deviation'] is None"
  # A tolerance it cannot reach: by default the shapes between the key-frames are full solves,
  # and the report says why; accepted explicitly, they come from the model, each with a warning.
  run -n 5 --reduced-tolerance 1e-12 --no-self-intersections -o strict --report s.json "$k0" "$k1"
  expect_status 0
  json_check s.json "r['reduced_model']['reached_tolerance'] is False" \
    "not any(s['reduced_model']['used'] for s in r['shapes'][1:-1])" \
    "all('above its tolerance 1e-12' in s['reduced_model']['choice'] for s in r['shapes'][1:-1])" \
    "all(s['reduced_model']['used'] and s['reduced_model']['certified'] for s in (r['shapes'][0], r['shapes'][-1]))"
  ! grep -q '^warning:' err.txt || fail "a warning without --reduced-uncertified: $(cat err.txt)"
  run -n 5 --reduced-tolerance 1e-12 --reduced-uncertified --no-self-intersections -o loose --report l.json "$k0" "$k1"
  expect_status 0
  json_check l.json "all(s['reduced_model']['used'] for s in r['shapes'])" \
    "[s['reduced_model']['certified'] for s in r['shapes']] == [True, False, False, False, True]"
  [ "$(grep -c '^warning: the shape at .* above its tolerance' err.txt)" -eq 3 ] || fail "not one warning per uncertified shape: $(cat err.txt)"
  grep -q "(3 above its tolerance)" err.txt || fail "the summary does not count the uncertified shapes: $(cat err.txt)"
  run -n 5 -q --reduced-uncertified --reduced-tolerance 1e-12 -o quiet "$k0" "$k1"
  expect_status 0
  [ ! -s err.txt ] || fail "-q still printed: $(cat err.txt)"
  run --reduced-tolerance -1 -o x.off "$k0" "$k1"
  expect_error "tolerance"
  # Weights outside the hull: the full solve, and the report says why.
  run -w -0.25,1.25 --reduced -o outside.off --report o.json "$k0" "$k1"
  expect_status 0
  json_check o.json "r['shapes'][0]['reduced_model']['used'] is False" \
    "'does not cover' in r['shapes'][0]['reduced_model']['choice']"
  # What it does not cover is refused before anything is computed.
  run --reduced --polish -o x.off "$k0" "$k1"
  expect_error "--reduced" "polish"
  printf '0.5 0.5\n%.0s' $(seq 1 2000) > uniform.txt
  run --reduced --vertex-weights uniform.txt -o x.off "$k0" "$k1"
  expect_error "--reduced" "--vertex-weights"
  [ ! -e x.off ] || fail "a refused run wrote its output"
  ;;
painted_weights_errors)
  nv=$(sed -n 2p "$k0" | awk '{print $1}')
  good() { python3 -c "import sys; print(''.join('0.25 0.75\n' for _ in range(int(sys.argv[1]))), end='')" "$1"; }
  # check_refused FILE WORD...: refused naming every WORD, for one shape and for -n, nothing written.
  check_refused() {
    local file=$1
    shift
    run --vertex-weights "$file" -o out.off --report r.json --preview p.svg "$k0" "$k1"
    expect_error "$@"
    run -n 3 --vertex-weights "$file" -o seq "$k0" "$k1"
    expect_error "$@"
    if [ -e out.off ] || [ -e r.json ] || [ -e p.svg ] || [ -e seq ]; then fail "output written for refused weights $file"; fi
  }
  good $((nv - 1)) >too_few.txt
  check_refused too_few.txt "too_few.txt:$((nv - 1)):" "$((nv - 1)) weight lines" "$nv vertices"
  { good "$nv"; echo "0.5 0.5"; } >too_many.txt
  check_refused too_many.txt "too_many.txt:$((nv + 1)):" "more weight lines"
  { echo "# header"; good 4; echo "0.2 0.3 0.5"; good $((nv - 5)); } >three_numbers.txt
  check_refused three_numbers.txt "three_numbers.txt:6:" "vertex 4" "3 weights for 2 key-frames"
  { good 2; echo "0.5"; good $((nv - 3)); } >one_number.txt
  check_refused one_number.txt "one_number.txt:3:" "vertex 2" "1 weights for 2 key-frames"
  { good 7; echo "0.5 abc"; good $((nv - 8)); } >not_a_number.txt
  check_refused not_a_number.txt "not_a_number.txt:8:" "'abc' is not a number"
  { good 9; echo "nan 1"; good $((nv - 10)); } >nan.txt
  check_refused nan.txt "nan.txt:10:" "vertex 9" "weight 0 is not finite"
  { good 3; echo "1 inf"; good $((nv - 4)); } >inf.txt
  check_refused inf.txt "inf.txt:4:" "weight 1 is not finite"
  { good 11; echo "0.5 0.4"; good $((nv - 12)); } >sum.txt
  check_refused sum.txt "sum.txt:12:" "vertex 11" "sum to 0.9"
  { good 11; echo "0.5 0.500000002"; good $((nv - 12)); } >sum_just_off.txt
  check_refused sum_just_off.txt "sum_just_off.txt:12:" "not to 1"
  # Within 1e-9 of one is accepted.
  { good 11; echo "0.5 0.5000000005"; good $((nv - 12)); } >sum_within.txt
  run --vertex-weights sum_within.txt -o within.off "$k0" "$k1"
  expect_status 0
  rm -f within.off
  run --vertex-weights no_such_file.txt -o out.off "$k0" "$k1"
  expect_error no_such_file.txt "cannot open"
  run --vertex-weights too_few.txt -t 0.5 -o out.off "$k0" "$k1"
  expect_error "--vertex-weights" "-t"
  expect_only too_few.txt too_many.txt three_numbers.txt one_number.txt not_a_number.txt nan.txt inf.txt sum.txt \
    sum_just_off.txt sum_within.txt
  ;;
*)
  fail "unknown case"
  ;;
esac

[ "$failures" -eq 0 ] && echo "PASS [$case_name]"
[ "$failures" -eq 0 ]
