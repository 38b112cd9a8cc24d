"""The README's quick start, as a new user runs it: a fresh clone of the repository in a
temporary folder, then the quick-start block's commands as written (the install step included),
then `scripts/demo` with a built-in case and with a case file given by a relative path; each
command's output files are checked.

Two things differ from a user's machine, both to keep the test command's time down: `cargo
install` installs into a folder of the test's (CARGO_INSTALL_ROOT, put first on PATH), not into
~/.cargo/bin; and the release profile is built without optimisation or LTO
(CARGO_PROFILE_RELEASE_* variables; 45 s instead of 5 min on 2 cores), in a build folder kept
under target/quickstart between runs. The commands themselves are the README's, read from it."""

import json
import os
import re
import shlex
import subprocess
import zipfile

import pytest

from conftest import ROOT, read_csv

START = "<!-- quick start"
END = "<!-- end of quick start -->"


def block_commands(page, start, end):
    """The commands of a page's marked shell block, comments stripped."""
    text = (ROOT / page).read_text()
    block = text[text.index(start):text.index(end)]
    body = re.search(r"```sh\n(.*?)```", block, re.S).group(1)
    lines = []
    for line in body.splitlines():
        code = line.split("#", 1)[0].strip()
        if code:
            lines.append(code)
    return lines


def quick_start_commands():
    """The commands of the README's quick-start block, the clone first."""
    return block_commands("README.md", START, END)


def run(cmd, cwd, env, with_stderr=False):
    r = subprocess.run(cmd, cwd=cwd, env=env, shell=True, capture_output=True, text=True,
                       timeout=1200)
    assert r.returncode == 0, f"{cmd}\n--- stdout\n{r.stdout}\n--- stderr\n{r.stderr}"
    return (r.stdout, r.stderr) if with_stderr else r.stdout


@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout: nothing to clone")
    base = tmp_path_factory.mktemp("quickstart")
    env = dict(os.environ)
    env.update({
        "CARGO_TARGET_DIR": str(ROOT / "target" / "quickstart"),
        "CARGO_INSTALL_ROOT": str(base / "cargo-root"),
        "PATH": f"{base / 'cargo-root' / 'bin'}{os.pathsep}{env['PATH']}",
        "CARGO_PROFILE_RELEASE_OPT_LEVEL": "0",
        "CARGO_PROFILE_RELEASE_LTO": "false",
        "CARGO_PROFILE_RELEASE_CODEGEN_UNITS": "256",
        "CARGO_PROFILE_RELEASE_INCREMENTAL": "false",
    })
    env.pop("CARGO_MANIFEST_DIR", None)
    commands = quick_start_commands()
    clone_cmd = commands[0]
    assert clone_cmd.startswith("git clone ") and clone_cmd.endswith("&& cd invsim"), clone_cmd
    # The repository's URL is this checkout: the clone holds what is committed, nothing else.
    run(f"git clone --quiet {shlex.quote(str(ROOT))} invsim", base, env)
    return base / "invsim", env, commands[1:]


def test_the_quick_start_installs_runs_and_exports(clone):
    repo, env, commands = clone
    assert commands[0].startswith("cargo install --path ."), commands
    outputs = [run(c, repo, env) for c in commands]
    installed = repo.parent / "cargo-root" / "bin" / "invsim"
    assert installed.is_file(), "cargo install put no invsim in its bin folder"
    # invsim inverse paper-5.1b: the histories, the summary and the plot.
    h = read_csv(repo / "5.1b.csv")
    assert h["time"][0] == 0.0 and h["time"][-1] == pytest.approx(60.0) and len(h["time"]) == 601
    assert min(h["delta_s"]) == pytest.approx(-0.3490658503988659)
    s = json.loads((repo / "5.1b.json").read_text())
    assert 13.0 < s["actuators"]["delta_s"]["seconds_at_limit"] < 16.0
    assert (repo / "5.1b.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "paper-5.1b" in outputs[1]
    # invsim export: both FMUs, each a zip with its model description and a linux64 binary.
    for name in ["NpsAuv", "NpsAuvInverse"]:
        with zipfile.ZipFile(repo / "fmu" / f"{name}.fmu") as z:
            names = z.namelist()
            assert "modelDescription.xml" in names
            assert f"binaries/linux64/{name}.so" in names, names
    # invsim inverse --list: every built-in case with its description.
    listing = outputs[3]
    for case in ["paper-4.1", "paper-5.1b", "paper-5.2a-guided", "paper-5.1b-rate"]:
        assert case in listing, listing
    # What the quick start writes is ignored by git: the clone stays clean.
    assert run("git status --porcelain", repo, env) == ""


def test_the_demo_takes_built_in_cases_and_relative_case_files(clone):
    repo, env, _ = clone
    out, err = run("scripts/demo paper-5.2a", repo, env, with_stderr=True)
    assert f"wrote {repo.resolve()}/demo-output/paper-5.2a.csv, .json and .png" in out, out
    # Every note once (the demo exports twice).
    notes = [line for line in err.splitlines() if line.startswith("note:")]
    assert len(notes) == len(set(notes)), err
    # Its last line puts the binary on the PATH, so that the README's `invsim ...` commands run.
    last = out.strip().splitlines()[-1]
    binary, export = last.removeprefix("invsim is ").split("; for the README's other commands: ")
    assert export.startswith("export PATH="), out
    assert run(f"{export} && cd / && command -v invsim", repo, env).strip() == binary, last
    assert "inverse" in run(f"{export} && cd / && invsim --help", repo, env)
    for ext in ["csv", "json", "png"]:
        assert (repo / "demo-output" / f"paper-5.2a.{ext}").stat().st_size > 0
    assert (repo / "fmu" / "NpsAuvInverse-paper-5.2a.fmu").is_file()
    # A case file given relative to where the user is, from another folder; no description.
    work = repo.parent / "work"
    (work / "cases").mkdir(parents=True)
    case = json.loads((repo / "examples" / "cases" / "paper-5.1a.json").read_text())
    case["name"] = "my-popup"
    case.pop("description", None)
    case.pop("paper", None)
    (work / "cases" / "popup.json").write_text(json.dumps(case))
    out = run(f"{shlex.quote(str(repo / 'scripts' / 'demo'))} cases/popup.json", work, env)
    # (Run from another folder, it says where it wrote: the clone's folders, as absolute paths.)
    assert f"wrote {repo.resolve()}/demo-output/popup.csv, .json and .png, and the FMUs in {repo.resolve()}/fmu/" in out, out
    assert (repo / "demo-output" / "popup.png").stat().st_size > 0
    assert json.loads((repo / "demo-output" / "popup.json").read_text())["case"] == "my-popup"
    assert (repo / "fmu" / "NpsAuvInverse-my-popup.fmu").is_file()


def test_the_plant_example_runs_as_the_guide_says(clone):
    """docs/guide/plants.md's example, its commands read from the page, in the fresh clone after
    the quick start: the C test FMUs built with gcc alone, the tank filled by the inverse, and
    NpsAuv.fmu as a plant."""
    repo, env, _ = clone
    commands = block_commands("docs/guide/plants.md", "<!-- plant example",
                              "<!-- end of plant example -->")
    assert commands[0].startswith("tests/c_fmu/build.sh fmu"), commands
    outputs = [run(c, repo, env) for c in commands]
    assert (repo / "fmu" / "Tank.fmu").is_file()
    assert "on plant Tank (model-exchange" in outputs[1], outputs[1]
    t = read_csv(repo / "tank.csv")
    assert t["time"][-1] == pytest.approx(60.0)
    # The level follows its smooth step from 1 to 2 m (within the loop's error, 7.4e-3 m).
    assert abs(t["h"][-1] - 2.0) < 0.01 and abs(t["h"][0] - 1.0) < 0.01
    assert json.loads((repo / "tank.json").read_text())["case"] == "tank-fill"
    assert (repo / "tank.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "on plant NpsAuv (model-exchange, 12 states" in outputs[2], outputs[2]
