"""Loads a report of `mpteb report` in headless Chromium (Selenium).

Usage: report_browser_test.py EPISODE_REPORT EXPERIMENT_REPORT SCREENSHOT_DIR

EPISODE_REPORT is DIR/report of an episode run with --bands, EXPERIMENT_REPORT
that of a two-episode experiment.  Checks: every page loads without console
errors (SEVERE entries, which include uncaught exceptions); in the episode's
player, moving the slider changes the clock and draws the robot (its colour at
its pose on the canvas, at a new place), the right arrow steps to the next
cycle and the planned band is drawn; the experiment's summary lists both
episodes with a player each, and one player starts.  Saves screenshots into
SCREENSHOT_DIR.  Exit 0 on success, 1 on a failed check.
"""

import math
import os
import sys

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys

ROBOT_RGB = (0x1F, 0x5F, 0xBF)  # viewer.js C.robot
BAND_RGB = (0xD6, 0x27, 0x28)  # viewer.js C.band


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def close(rgb, want, tolerance=12):
    return all(abs(a - b) <= tolerance for a, b in zip(rgb, want))


def check_console(driver, page):
    errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    if errors:
        fail(page + ": console errors: " + "; ".join(e["message"] for e in errors))


# The canvas pixel (device pixels) at world point (x, y), as [r, g, b].
PIXEL_JS = """
const p = window.mptebPlayer;
const [cx, cy] = p.toCanvas(arguments[0], arguments[1]);
const d = p.ctx.getImageData(Math.round(cx * p.dpr), Math.round(cy * p.dpr),
                             1, 1).data;
return [d[0], d[1], d[2]];
"""


def robot_pixel(driver):
    """The robot's pose and the pixel half a radius behind its centre (the
    heading line runs forward from the centre)."""
    pose = driver.execute_script("return window.mptebPlayer.robotPose();")
    radius = driver.execute_script("return window.mptebPlayer.robotRadius;")
    x = pose["x"] - 0.5 * radius * math.cos(pose["theta"])
    y = pose["y"] - 0.5 * radius * math.sin(pose["theta"])
    return pose, driver.execute_script(PIXEL_JS, x, y)


def main():
    if len(sys.argv) != 4:
        fail("usage: report_browser_test.py EPISODE_REPORT EXPERIMENT_REPORT "
             "SCREENSHOT_DIR")
    report, experiment, shots = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(shots, exist_ok=True)
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu",
                 "--disable-dev-shm-usage", "--window-size=1400,1050",
                 "--force-device-scale-factor=1"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"),
                              options=options)
    try:
        index = "file://" + os.path.abspath(os.path.join(report, "index.html"))
        driver.get(index)
        check_console(driver, "index.html")
        title = driver.find_element(By.ID, "title").text
        if not title.startswith("Episode "):
            fail("index.html: title %r, expected 'Episode ...'" % title)
        link = driver.find_element(By.CSS_SELECTOR, "a.open-player")
        href = link.get_attribute("href")
        driver.save_screenshot(os.path.join(shots, "report_index.png"))
        print("index.html: title %r, player %s" % (title, href))

        driver.get(href)
        check_console(driver, "player")
        if not driver.execute_script("return !!window.mptebPlayer"):
            fail("player: no window.mptebPlayer (the script did not start)")
        clock = driver.find_element(By.ID, "clock")
        before = clock.text
        start_pose, _ = robot_pixel(driver)

        # The slider to 60% of the episode, as a user drags it.
        slider = driver.find_element(By.ID, "slider")
        driver.execute_script(
            "const s = arguments[0];"
            "s.value = +s.min + 0.6 * (s.max - s.min);"
            "s.dispatchEvent(new Event('input', {bubbles: true}));", slider)
        after = clock.text
        if after == before:
            fail("player: the clock still reads %r after the slider moved" % after)
        pose, rgb = robot_pixel(driver)
        if not close(rgb, ROBOT_RGB):
            fail("player: pixel %s at the robot (%.2f, %.2f), expected the "
                 "robot's colour %s" % (rgb, pose["x"], pose["y"], ROBOT_RGB))
        moved = ((pose["x"] - start_pose["x"]) ** 2 +
                 (pose["y"] - start_pose["y"]) ** 2) ** 0.5
        if moved < 0.1:
            fail("player: the robot moved only %.3f m between t = %s and %s" %
                 (moved, before, after))
        print("player: clock %r -> %r, robot drawn at (%.2f, %.2f), pixel %s"
              % (before, after, pose["x"], pose["y"], rgb))

        # The band of the current cycle: some pose of it in the band's colour
        # (its first poses lie under the robot).
        band = driver.execute_script(
            "const p = window.mptebPlayer;"
            "return p.d.bands[p.cycleIndex()].band;")
        points = [(band[j + 1], band[j + 2]) for j in range(0, len(band), 4)]
        if not points:
            fail("player: the current cycle has no band")
        hits = sum(close(driver.execute_script(PIXEL_JS, x, y), BAND_RGB, 40)
                   for x, y in points)
        if hits == 0:
            fail("player: none of the band's %d poses is drawn in its colour"
                 % len(points))
        print("player: %d of %d band poses in the band's colour" %
              (hits, len(points)))

        # The right arrow: on to the next cycle.
        next_t = driver.execute_script(
            "const p = window.mptebPlayer;"
            "return p.cycles.t[p.cycleIndex() + 1];")
        driver.find_element(By.TAG_NAME, "body").send_keys(Keys.ARROW_RIGHT)
        want = "t = %.2f s" % next_t
        if not clock.text.startswith(want):
            fail("player: after the right arrow the clock reads %r, expected "
                 "%r" % (clock.text, want))
        cycle = driver.find_element(By.ID, "cycle").text
        if "status" not in cycle or "command" not in cycle:
            fail("player: the cycle panel lacks status or command: %r" % cycle)
        check_console(driver, "player after the slider and the arrow")
        shot = os.path.join(shots, "report_player.png")
        driver.save_screenshot(shot)
        print("player: right arrow -> %r; screenshot %s" % (clock.text, shot))

        driver.get("file://" +
                   os.path.abspath(os.path.join(experiment, "index.html")))
        check_console(driver, "experiment index.html")
        links = driver.find_elements(By.XPATH,
                                     "//table//a[starts-with(., 'play')]")
        if len(links) != 2:
            fail("experiment index.html: %d player links, expected 2" %
                 len(links))
        driver.save_screenshot(os.path.join(shots, "report_experiment.png"))
        href = links[1].get_attribute("href")
        driver.get(href)
        check_console(driver, "experiment player " + href)
        cycles = driver.execute_script(
            "return window.mptebPlayer ? window.mptebPlayer.cycles.t.length "
            ": 0;")
        bands = driver.execute_script(
            "return window.mptebPlayer.d.bands ? "
            "window.mptebPlayer.d.bands.length : 0;")
        if cycles == 0 or bands != cycles:
            fail("experiment player: %d cycles, %d cycles of bands" %
                 (cycles, bands))
        print("experiment: 2 episodes listed; %s: %d cycles with bands" %
              (href.rsplit("/", 1)[-1], cycles))
    finally:
        driver.quit()
    print("PASS")


if __name__ == "__main__":
    main()
