#!/usr/bin/env python3
"""Opens a page in headless Chromium through ChromeDriver (W3C WebDriver over HTTP, standard
library only) and checks that every <img> loaded and every link to a file resolves.
Usage: webdriver_check.py PAGE SCREENSHOT.png. Exit 0 when all is well, 1 otherwise."""
import base64
import json
import os
import socket
import subprocess
import sys
import time
import urllib.request


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def call(base, method, path, body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(base + path, data=data, method=method, headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=60) as r:
        return json.loads(r.read())["value"]


def main():
    page, shot = os.path.abspath(sys.argv[1]), sys.argv[2]
    port = free_port()
    driver = subprocess.Popen(["chromedriver", f"--port={port}"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(100):
            try:
                call(base, "GET", "/status")
                break
            except OSError:
                time.sleep(0.1)
        caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome", "goog:chromeOptions": {
            "binary": "/usr/bin/chromium",
            "args": ["--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1600,1200",
                     "--allow-file-access-from-files"]}}}}
        session = call(base, "POST", "/session", caps)["sessionId"]
        s = f"/session/{session}"
        try:
            call(base, "POST", s + "/url", {"url": "file://" + page})
            # Wait for the load event, then read every picture's state.
            for _ in range(100):
                if call(base, "POST", s + "/execute/sync", {"script": "return document.readyState", "args": []}) == "complete":
                    break
                time.sleep(0.1)
            images = call(base, "POST", s + "/execute/sync", {"script": """
                return Array.from(document.images).map(i => ({src: i.getAttribute('src'), complete: i.complete,
                    width: i.naturalWidth, height: i.naturalHeight}));""", "args": []})
            links = call(base, "POST", s + "/execute/sync", {"script": """
                return Array.from(document.querySelectorAll('a')).map(a => a.href);""", "args": []})
            png = call(base, "GET", s + "/screenshot")
            with open(shot, "wb") as f:
                f.write(base64.b64decode(png))
        finally:
            call(base, "DELETE", s)
    finally:
        driver.terminate()
        driver.wait()
    bad = [i["src"] for i in images if not (i["complete"] and i["width"] > 0 and i["height"] > 0)]
    dead = [h for h in links if h.startswith("file://") and not os.path.exists(urllib.request.url2pathname(h[7:]))]
    print(f"{page}: {len(images)} pictures, {len(images) - len(bad)} loaded; {len(links)} links, "
          f"{len(links) - len(dead)} to files that exist; screenshot {shot}")
    for b in bad:
        print(f"  picture did not load: {b}")
    for d in dead:
        print(f"  link to a missing file: {d}")
    return 1 if bad or dead or not images else 0


if __name__ == "__main__":
    sys.exit(main())
