#!/usr/bin/env bash
# Opens a run's report.html in headless Chromium (Debian's `chromium`) and checks what a
# reader sees: every image loaded and decoded (naturalWidth > 0 once the page has loaded),
# and every local link pointing at a file that exists. The page is read from a copy of
# the run's report and figures, so nothing is written in the run folder.
# usage: scripts/check-html.sh RUN_DIR   (make -f Makefile.pipeline check-html WORKFLOW=W)
set -u
run=$1
[ -f "$run/report.html" ] || { echo "check-html: no $run/report.html (make it with: make -f Makefile.pipeline report)" >&2; exit 2; }
command -v chromium > /dev/null || { echo "check-html: chromium is not installed (apt-get install chromium)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$run/report.html" "$run"/*.png "$run"/*.svg "$tmp/" 2> /dev/null
# After the load, the page records its images' state in the body's attributes.
cat >> "$tmp/report.html" <<'JS'
<script>
window.addEventListener("load", () => {
  const images = Array.from(document.images);
  const broken = images.filter(i => !i.complete || i.naturalWidth === 0).map(i => i.getAttribute("src"));
  document.body.setAttribute("data-images", String(images.length));
  document.body.setAttribute("data-broken", broken.join(" ") || "none");
});
</script>
JS
dom=$(chromium --headless --no-sandbox --disable-gpu --allow-file-access-from-files \
  --virtual-time-budget=10000 --dump-dom "file://$tmp/report.html" 2> "$tmp/chromium.err") ||
  { echo "check-html: chromium failed:"; tail -5 "$tmp/chromium.err"; exit 1; }
images=$(grep -o 'data-images="[0-9]*"' <<<"$dom" | grep -o '[0-9]*')
broken=$(grep -o 'data-broken="[^"]*"' <<<"$dom" | sed 's/data-broken="//; s/"$//')
[ -n "$images" ] || { echo "check-html: the page did not finish loading"; exit 1; }
fail=0
[ "$broken" = none ] || { echo "check-html: images not loaded: $broken"; fail=1; }
links=0
for href in $(grep -o 'href="[^"#:]*"' "$run/report.html" | sed 's/^href="//; s/"$//' | sort -u); do
  links=$((links + 1))
  [ -e "$run/$href" ] || { echo "check-html: broken link: $href"; fail=1; }
done
[ "$fail" = 0 ] && echo "check-html: $run/report.html: $images images loaded, $links local links resolve"
exit "$fail"
