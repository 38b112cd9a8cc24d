"""The browser explorer (web/, built by scripts/web into target/web) in a real browser: Debian's
Chromium, headless, driven by selenium through Debian's chromedriver. The page's runs are the
CLI's: its #summary equals `invsim inverse ... --summary` bit for bit (but the wall time), its
downloads equal the CLI's CSV and give the same run; a slider moves the plot and the summary; bad
input is shown as the CLI's message with the last result kept and nothing thrown to the console.
The time from a slider move to the redrawn plots is measured in the page and printed."""

import functools
import http.server
import json
import os
import shutil
import subprocess
import threading
import time
import zlib
from pathlib import Path

import pytest

from conftest import BIN, ROOT

WEB = Path(os.environ.get("INVSIM_WEB_DIR", ROOT / "target" / "web")).resolve()
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"

# (Imported plainly: a missing selenium fails the run, it does not collect zero tests.)
from selenium import webdriver  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import Select  # noqa: E402


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def site():
    if not (WEB / "index.html").exists() or not (WEB / "invsim.wasm").exists():
        pytest.skip(f"no explorer build in {WEB}: scripts/web builds it")
    handler = functools.partial(QuietHandler, directory=str(WEB))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    if not (Path(CHROMIUM).exists() and Path(CHROMEDRIVER).exists()):
        pytest.skip("Debian's chromium and chromium-driver are needed (scripts/setup-browser)")
    downloads = tmp_path_factory.mktemp("downloads")
    o = webdriver.ChromeOptions()
    o.binary_location = CHROMIUM
    for a in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic",
              "--no-first-run", "--disable-background-networking", "--disable-component-update",
              "--disable-sync", "--window-size=1500,1100",
              f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}"]:
        o.add_argument(a)
    o.add_experimental_option("prefs", {"download.default_directory": str(downloads),
                                        "download.prompt_for_download": False})
    o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(options=o, service=webdriver.ChromeService(CHROMEDRIVER))
    driver.downloads = downloads
    yield driver
    driver.quit()


def open_page(driver, url):
    driver.get(url)
    deadline = time.time() + 30
    while driver.execute_script("return document.body.dataset.ready") != "1":
        assert time.time() < deadline, "the page did not get ready in 30 s"
        assert not error_text(driver).startswith("error: the engine did not start"), error_text(driver)
        time.sleep(0.05)


def summary(driver):
    return json.loads(driver.find_element(By.ID, "summary").get_attribute("textContent"))


def error_text(driver):
    e = driver.find_element(By.ID, "error")
    return e.get_attribute("textContent") if e.is_displayed() else ""


def console_errors(driver):
    return [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "WARNING")]


def cli(*args, check=True):
    return subprocess.run([str(BIN), *args], capture_output=True, text=True, check=check)


def cli_summary(tmp_path, case, *sets):
    out = tmp_path / "cli-summary.json"
    args = ["inverse", case, "--summary", str(out), "--out", str(tmp_path / "cli.csv"), "-q"]
    for s in sets:
        args += ["--set", s]
    cli(*args)
    return json.loads(out.read_text())


def without_wall_time(s):
    s = dict(s)
    assert s.pop("wall_time_s") > 0
    return s


def wait_for_download(folder, name):
    path = Path(folder) / name
    deadline = time.time() + 20
    while not path.exists() or any(Path(folder).glob("*.crdownload")):
        assert time.time() < deadline, f"no download {name} in {folder}: {list(Path(folder).iterdir())}"
        time.sleep(0.05)
    return path


def test_the_page_runs_a_case_as_the_cli_does(site, browser, tmp_path):
    open_page(browser, site + "?case=paper-5.1a&set=loop3_peak=45deg")
    page = summary(browser)
    cli_s = cli_summary(tmp_path, "paper-5.1a", "loop3_peak=45deg")
    assert without_wall_time(page) == without_wall_time(cli_s)
    # The pop-up to 45 deg takes the stern plane to about 18 of its 20 deg.
    assert 15 < page["figures"]["max_abs_delta_s_deg"] < 20
    command = browser.find_element(By.ID, "command").text.splitlines()
    assert command[0] == "invsim inverse paper-5.1a --set loop3_peak=45deg"
    assert command[-1] == "invsim inverse paper-5.1a.json"
    advice = browser.find_element(By.ID, "advice").text
    assert "largest stable RK4 step" in advice
    assert len(browser.find_elements(By.CSS_SELECTOR, "#plots canvas")) == 7

    # The CSV download is the CLI's --out, byte for byte.
    browser.find_element(By.ID, "download-csv").click()
    csv = wait_for_download(browser.downloads, "paper-5.1a.csv")
    assert csv.read_bytes() == (tmp_path / "cli.csv").read_bytes()
    # The case file download, run by the CLI without --set, gives the same run.
    browser.find_element(By.ID, "download-case").click()
    case_file = wait_for_download(browser.downloads, "paper-5.1a.json")
    again = without_wall_time(cli_summary(tmp_path, str(case_file)))
    # (A file that changes a built-in case is named as edited.)
    assert again.pop("case") == "paper-5.1a-edited"
    assert again == {k: v for k, v in without_wall_time(cli_s).items() if k != "case"}
    assert console_errors(browser) == []


def test_a_slider_moves_the_plots_and_the_summary(site, browser, tmp_path):
    open_page(browser, site + "?case=paper-5.1a&set=loop3_peak=45deg")
    before = summary(browser)
    canvases = browser.find_elements(By.CSS_SELECTOR, "#plots canvas")
    pixels = [browser.execute_script("return arguments[0].toDataURL()", c) for c in canvases]
    slider = browser.find_element(By.ID, "slider-loop3_peak")
    n = browser.execute_script("return window.invsimTimings.length")
    for _ in range(4):
        slider.send_keys(Keys.ARROW_RIGHT)  # a step of 0.5 deg each
        time.sleep(0.1)  # (a person's pace: one run each)
    # Wait for the last move's run to be recorded (polled every 0.25 s: a poll is a script run
    # in the page, so not too often).
    deadline = time.time() + 30
    while not ("loop3_peak=47deg" in browser.current_url
               and browser.execute_script("return window.invsimTimings.length") > n):
        assert time.time() < deadline, f"no run recorded after the moves: {browser.current_url}"
        time.sleep(0.25)
    time.sleep(0.25)
    timings = browser.execute_script("return window.invsimTimings")[n:]
    assert timings, "the page recorded no timing"
    print("\nexplorer, paper-5.1a (a 60 s manoeuvre), in the page, per run of 4 slider moves: "
          "plots redrawn " + ", ".join(f"{t['ms']:.1f}" for t in timings)
          + " ms (the engine " + ", ".join(f"{t['engine_ms']:.1f}" for t in timings)
          + " ms); verified and summarised " + ", ".join(f"{t['summary_ms']:.1f}" for t in timings)
          + " ms after the move")
    assert all(t["ok"] for t in timings)
    after = summary(browser)
    assert after["figures"]["max_abs_delta_s_deg"] != before["figures"]["max_abs_delta_s_deg"]
    assert after["figures"]["max_abs_z_m"] > before["figures"]["max_abs_z_m"]  # a higher pop-up
    # The summary after the move is the CLI's for the URL's settings.
    assert without_wall_time(after) == without_wall_time(
        cli_summary(tmp_path, "paper-5.1a", "loop3_peak=47deg"))
    now = [browser.execute_script("return arguments[0].toDataURL()", c)
           for c in browser.find_elements(By.CSS_SELECTOR, "#plots canvas")]
    changed = [a != b for a, b in zip(pixels, now)]
    assert changed[4] and changed[5], changed  # the pitch loop's panels redrawn
    # A screenshot that is not blank: many pixels differ from their neighbours.
    png = browser.get_screenshot_as_png()
    (WEB.parent / "explorer-screenshot.png").write_bytes(png)  # for people to look at
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    raw = zlib.decompress(b"".join(chunks(png, b"IDAT")))
    busy = sum(1 for b in raw[::7] if b) / len(raw[::7])
    assert busy > 0.02 and len(set(raw)) > 100, (busy, len(set(raw)))
    assert console_errors(browser) == []


def chunks(png, kind):
    i = 8
    while i < len(png):
        n = int.from_bytes(png[i:i + 4], "big")
        if png[i + 4:i + 8] == kind:
            yield png[i + 8:i + 8 + n]
        i += 12 + n


def test_bad_input_shows_the_cli_message_and_keeps_the_last_result(site, browser, tmp_path):
    open_page(browser, site + "?case=paper-5.1a")
    good = summary(browser)
    url = browser.current_url

    # A malformed case file pasted in: the CLI's message for the same text.
    bad = '{"name": "broken", "stop_time": 60,\n "loops": [ {"output": "theta"'
    browser.find_element(By.ID, "case-text").send_keys(bad)
    browser.find_element(By.ID, "run-pasted").click()
    (tmp_path / "broken.json").write_text(bad)
    expected = cli("inverse", str(tmp_path / "broken.json"), check=False)
    assert expected.returncode != 0
    message = expected.stderr.strip().splitlines()[-1]
    assert error_text(browser) == message.replace(str(tmp_path / "broken.json"), "the pasted case")
    assert summary(browser) == good and browser.current_url == url

    # A good case pasted in: run, named by the file the page downloads, as the CLI runs it.
    mine = json.loads((ROOT / "examples" / "cases" / "paper-5.1a.json").read_text())
    mine["name"] = "my-popup"
    mine["stop_time"] = 50
    text = json.dumps(mine, indent=1)
    box = browser.find_element(By.ID, "case-text")
    box.clear()
    browser.execute_script("arguments[0].value = arguments[1]", box, text)
    browser.find_element(By.ID, "run-pasted").click()
    assert error_text(browser) == ""
    assert browser.find_element(By.ID, "command").text == "invsim inverse my-popup.json"
    (tmp_path / "my-popup.json").write_text(text)
    assert without_wall_time(summary(browser)) == without_wall_time(
        cli_summary(tmp_path, str(tmp_path / "my-popup.json")))
    open_page(browser, site + "?case=paper-5.1a")
    good = summary(browser)

    # A gain that makes the loop diverge, typed into its field: the CLI's warnings and error.
    field = browser.find_element(By.ID, "value-loop3_gain")
    field.clear()
    field.send_keys("1000000", Keys.TAB)
    deadline = time.time() + 20
    while not error_text(browser):
        assert time.time() < deadline
        time.sleep(0.02)
    expected = cli("inverse", "paper-5.1a", "--set", "loop3_gain=1000000", "-q", check=False)
    assert expected.returncode != 0
    assert error_text(browser) == expected.stderr.strip()
    assert "diverge" in error_text(browser)
    assert summary(browser) == good

    # An unknown --set name in the URL.
    open_page(browser, site + "?case=paper-5.1a&set=loop3_peek=45deg")
    expected = cli("inverse", "paper-5.1a", "--set", "loop3_peek=45deg", check=False)
    assert error_text(browser) == expected.stderr.strip()
    assert "loop3_peek" in error_text(browser)
    assert console_errors(browser) == []


def test_the_vehicle_picker_flies_remus100_as_the_cli_does(site, browser, tmp_path):
    open_page(browser, site + "?case=paper-5.1a")
    vehicle = Select(browser.find_element(By.ID, "vehicle-select"))
    assert [o.text for o in vehicle.options] == ["NPS AUV II", "REMUS 100"]
    assert vehicle.first_selected_option.text == "NPS AUV II"
    vehicle.select_by_visible_text("REMUS 100")
    # The case list is REMUS 100's, and its first case has run.
    cases = Select(browser.find_element(By.ID, "case-select"))
    names = [o.get_attribute("value") for o in cases.options]
    assert names and all(n.startswith("remus100-") for n in names), names
    assert {"remus100-turn", "remus100-turn-current", "remus100-popup"} <= set(names)
    deadline = time.time() + 30
    while summary(browser).get("case") != names[0]:
        assert time.time() < deadline, f"{names[0]} did not run: {error_text(browser)}"
        time.sleep(0.05)
    assert without_wall_time(summary(browser)) == without_wall_time(cli_summary(tmp_path, names[0]))
    # A link to a REMUS case opens with its vehicle picked; its settings apply as --set.
    open_page(browser, site + "?case=remus100-turn-current&set=current_speed=0.3")
    assert Select(browser.find_element(By.ID, "vehicle-select")).first_selected_option.text == "REMUS 100"
    page = summary(browser)
    assert without_wall_time(page) == without_wall_time(
        cli_summary(tmp_path, "remus100-turn-current", "current_speed=0.3"))
    assert page["actuators"]["delta_r_actual"]["max"] > 0
    assert console_errors(browser) == []


def test_the_served_folder_holds_the_page_and_nothing_else():
    # scripts/web's output is served as it is: no build artifacts, no test leftovers.
    assert sorted(p.name for p in WEB.iterdir()) == ["explorer.js", "index.html", "invsim.wasm"]
