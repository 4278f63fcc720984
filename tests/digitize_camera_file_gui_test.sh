#!/usr/bin/env bash
# skjump digitize on a dim 12-bit Photron MRAW (written here by an independent Python packer:
# levels 400-1400 of 4095, 12 bits packed most significant bit first, a .cih beside it), under
# Xvfb: the frame is shown through the clip's automatic contrast window (the dim clip fills the
# display's grey range), and the display keys change it: i raises the brightness by 16 grey
# levels, l raises the contrast (x1.25 about mid grey), r restores the first view exactly.
set -euo pipefail
SKJUMP=${1:?usage: digitize_camera_file_gui_test.sh path/to/skjump}
tmp=$(mktemp -d)
. "$(dirname "$0")/gui_driver.sh"

$PY - "$tmp/clip" <<'PY'
import sys, numpy as np
stem = sys.argv[1]
w, h, n = 320, 240, 12
frames = []
for k in range(n):
    img = np.tile(np.linspace(400, 1400, w), (h, 1))
    img[100:140, 100 + 4 * k:140 + 4 * k] = 1300
    frames.append(np.round(img).astype(np.uint16))
with open(stem + ".mraw", "wb") as f:
    for img in frames:
        v = img.reshape(-1, 2).astype(np.uint32)
        packed = np.empty((v.shape[0], 3), np.uint8)
        packed[:, 0] = v[:, 0] >> 4
        packed[:, 1] = ((v[:, 0] & 0xF) << 4) | (v[:, 1] >> 8)
        packed[:, 2] = v[:, 1] & 0xFF
        f.write(packed.tobytes())
open(stem + ".cih", "w").write(
    "#Camera Information Header\nRecord Rate(fps) : 1000\nStart Frame : -2\nTotal Frame : %d\nImage Width : %d\n"
    "Image Height : %d\nColor Type : Mono\nColor Bit : 12\nFile Format : MRaw\nEffectiveBit Depth : 12\n"
    "EffectiveBit Side : Lower\n" % (n, w, h))
PY

"$SKJUMP" digitize --help >"$tmp/help.txt"
grep -q "brightness / contrast" "$tmp/help.txt" || fail "digitize --help does not list the display keys"

gui_start_display
OUT="$tmp/landmarks.csv"
app_start "$SKJUMP" digitize "$tmp/clip.mraw" --out "$OUT" --scale 2
wait_ack "event [0-9]+: ready"
find_window '^skjump digitize$' 700 600
key h
key p; cp "$OUT.screenshot-0.png" "$tmp/plain.png"
key i; key p; cp "$OUT.screenshot-0.png" "$tmp/bright.png"
grep -q "display contrast 1.00, brightness +16" "$tmp/app.log" || fail "brightness key not acknowledged"
key r; key l; key p; cp "$OUT.screenshot-0.png" "$tmp/contrast.png"
key r; key p; cp "$OUT.screenshot-0.png" "$tmp/reset.png"
xdotool key Escape
wait_ack "event [0-9]+: quit \(Esc\)"
app_wait 0
$PY - "$tmp" <<'PY' || fail "display window"
import sys, cv2, numpy as np
d = sys.argv[1]
view = lambda name: cv2.imread(f"{d}/{name}.png", cv2.IMREAD_GRAYSCALE)[10:470, 10:630].astype(float)
plain, bright, contrast, reset = (view(n) for n in ["plain", "bright", "contrast", "reset"])
print(f"  plain: grey {plain.min():.0f}-{plain.max():.0f}, mean {plain.mean():.1f}; +brightness mean {bright.mean():.1f}; "
      f"+contrast std {contrast.std():.1f} vs {plain.std():.1f}; reset max diff {np.abs(reset - plain).max():.0f}")
ok = plain.min() <= 8 and plain.max() >= 245           # the dim 12-bit clip fills the display range
ok &= 12 <= bright.mean() - plain.mean() <= 17         # +16 grey levels (less where already white)
ok &= contrast.std() > 1.1 * plain.std()
ok &= np.abs(reset - plain).max() == 0
sys.exit(0 if ok else 1)
PY
echo "digitize on a 12-bit MRAW: OK"
