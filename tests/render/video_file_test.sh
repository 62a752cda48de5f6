#!/usr/bin/env bash
# The MP4 that `rpb render` writes is one browsers like (docs/rendering.md, "The files"), checked
# by ffprobe on the file itself: the moov box comes before mdat (faststart), no two keyframes are
# more than 2 s apart, the pixels are yuv420p and tagged BT.601 (smpte170m, limited range).
# Usage: video_file_test.sh RPB_EXE
set -euo pipefail
rpb=$1
command -v ffprobe >/dev/null || { echo "ffprobe is not installed"; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A random policy on DST for three episodes at 30 fps: several seconds of video. The path has a
# space in it, which the pipeline must quote.
out="$dir/a video.mp4"
"$rpb" render --world dst --backend grid --episodes 3 --seed 2 --width 320 --height 240 --out "$out" >/dev/null

# Top-level boxes in file order.
boxes=$(ffprobe -v trace "$out" 2>&1 | grep -oE "type:'(ftyp|moov|mdat)' parent:'root'" | cut -d"'" -f2 | tr '\n' ' ')
[ "$boxes" = "ftyp moov mdat " ] || fail "top-level boxes are '$boxes', expected 'ftyp moov mdat'"

stream() { ffprobe -v error -select_streams v:0 -show_entries "stream=$1" -of default=nw=1:nk=1 "$out"; }
[ "$(stream codec_name)" = h264 ] || fail "codec $(stream codec_name)"
[ "$(stream pix_fmt)" = yuv420p ] || fail "pixel format $(stream pix_fmt)"
[ "$(stream color_space)" = smpte170m ] || fail "colour matrix $(stream color_space), expected smpte170m (BT.601)"
[ "$(stream color_primaries)" = smpte170m ] || fail "colour primaries $(stream color_primaries)"
[ "$(stream color_transfer)" = smpte170m ] || fail "colour transfer $(stream color_transfer)"
[ "$(stream color_range)" = tv ] || fail "colour range $(stream color_range)"

# Keyframe times (seconds), and the duration: no gap of more than 2 s, the last one included.
duration=$(ffprobe -v error -show_entries format=duration -of default=nw=1:nk=1 "$out")
ffprobe -v error -select_streams v:0 -skip_frame nokey -show_entries frame=pts_time -of csv=p=0 "$out" >"$dir/keys"
awk -v d="$duration" '
  { t = $1 + 0; if (NR == 1 && t > 0.001) { print "first keyframe at " t; bad = 1 }
    if (NR > 1 && t - prev > 2.0) { print "keyframes " prev " and " t " are more than 2 s apart"; bad = 1 }
    prev = t; n++ }
  END { if (d - prev > 2.0) { print "last keyframe " prev " s, video " d " s"; bad = 1 }
        if (d < 4) { print "video only " d " s: too short to test the interval"; bad = 1 }
        if (n < 2) { print "only " n " keyframes"; bad = 1 }
        exit bad }' "$dir/keys" || fail "keyframe interval"
echo "ok: $(wc -l <"$dir/keys") keyframes in $duration s, boxes $boxes"
