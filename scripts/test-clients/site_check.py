"""Checks a static HTML site (make report-html's): every local link and image names a file that
exists, every image decodes in headless Chromium (naturalWidth > 0 after the page's load event),
and the index shows the ledger figure.
Usage: site_check.py SITE_DIR CHROMIUM  (exit status 1 on any broken link or image)"""
import html.parser
import json
import os
import subprocess
import sys
import tempfile
import urllib.parse

# Headless flags for a machine with no GPU, no sandbox and no network.
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--virtual-time-budget=10000", "--dump-dom"]
PROBE = """<script>
window.addEventListener("load", () => {
  const broken = [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute("src"));
  document.body.setAttribute("data-images", String(document.images.length));
  document.body.setAttribute("data-broken", JSON.stringify(broken));
});
</script>"""


# Images a page must show (and Chromium must decode): the ledger as a figure on the index.
REQUIRED_IMAGES = {"index.html": ["ledger/ledger.png"]}


class Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.targets = []  # (tag, url)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "a" and a.get("href"):
            self.targets.append(("a", a["href"]))
        if tag == "img" and a.get("src"):
            self.targets.append(("img", a["src"]))


def local_file(page, url):
    """The file a relative URL names, or None for other schemes and in-page anchors."""
    parts = urllib.parse.urlsplit(url)
    if parts.scheme or parts.netloc or not parts.path:
        return None
    return os.path.normpath(os.path.join(os.path.dirname(page), urllib.parse.unquote(parts.path)))


def images_in_chromium(chromium, page, profile):
    probe = os.path.abspath(os.path.join(os.path.dirname(page), ".site-check-" + os.path.basename(page)))
    with open(page, encoding="utf-8") as f:
        text = f.read()
    with open(probe, "w", encoding="utf-8") as f:
        f.write(text.replace("</body>", PROBE + "</body>"))
    try:
        dom = subprocess.run([chromium, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "file://" + probe],
                             capture_output=True, text=True, timeout=120).stdout
    finally:
        os.remove(probe)
    attrs = {}

    class Body(html.parser.HTMLParser):
        def handle_starttag(self, tag, a):
            if tag == "body":
                attrs.update(dict(a))
    Body().feed(dom)
    if "data-broken" not in attrs:
        return None, ["the page did not finish loading in Chromium"]
    return int(attrs["data-images"]), [f"image does not load: {src}" for src in json.loads(attrs["data-broken"])]


def main():
    site, chromium = sys.argv[1], sys.argv[2]
    pages = sorted(os.path.join(root, n) for root, _, names in os.walk(site) for n in names if n.endswith(".html"))
    problems, links, images = [], 0, 0
    with tempfile.TemporaryDirectory(prefix="site-check-chromium-") as profile:
        for page in pages:
            parser = Links()
            with open(page, encoding="utf-8") as f:
                parser.feed(f.read())
            rel = os.path.relpath(page, site)
            images_here = [url for tag, url in parser.targets if tag == "img"]
            for required in REQUIRED_IMAGES.get(rel, []):
                if required not in images_here:
                    problems.append(f"{rel}: no image {required}")
            for tag, url in parser.targets:
                target = local_file(page, url)
                if target is None:
                    continue
                links += tag == "a"
                if not os.path.exists(target):
                    problems.append(f"{os.path.relpath(page, site)}: {tag} {url} names a missing file")
            count, broken = images_in_chromium(chromium, page, profile)
            images += count or 0
            problems += [f"{os.path.relpath(page, site)}: {p}" for p in broken]
    for page in REQUIRED_IMAGES:
        if not os.path.exists(os.path.join(site, page)):
            problems.append(f"{page}: missing (it must show {', '.join(REQUIRED_IMAGES[page])})")
    for p in problems:
        print("FAIL", p)
    print(f"  {len(pages)} pages, {links} local links, {images} images loaded in Chromium, {len(problems)} problems")
    sys.exit(1 if problems or not pages else 0)


if __name__ == "__main__":
    main()
