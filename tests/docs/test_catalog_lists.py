"""The documentation's lists that repeat the catalog (scenarios/catalog.def), and its links.

- the README's scenario table and the sections of docs/user/exercises.md list exactly the catalog's
  scenarios;
- docs/derivations/check_all.py runs a script for every docs/derivations/NAME.py, and each names the
  test file of the convention scenarios/NAME/NAME_test.cc;
- docs/seed-answers.yaml names only catalog scenarios;
- every relative markdown link of README.md and docs/**/*.md points to a file (and heading) that exists;
- the controller example of docs/user/own-controller.md is the one tests/core/readme_example_test.cc
  compiles.
"""
import glob
import importlib.util
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DERIVATIONS = os.path.join(ROOT, "docs", "derivations")
HELPERS = {"common.py", "check_all.py"}  # docs/derivations/ files that derive nothing themselves


def read(path):
    with open(os.path.join(ROOT, path), encoding="utf-8") as f:
        return f.read()


def catalog():
    names = re.findall(r"^ROBOSIM_SCENARIO\(([a-z0-9_]+),", read("scenarios/catalog.def"), re.M)
    assert names, "no ROBOSIM_SCENARIO(...) line in scenarios/catalog.def"
    return names


def doc_files():
    files = ["README.md"] + sorted(os.path.relpath(p, ROOT) for p in glob.glob(os.path.join(ROOT, "docs", "**", "*.md"),
                                                                              recursive=True))
    return files


def section(text, heading):
    """The lines of the section under `heading` (a '## ' line), up to the next heading of its level."""
    lines = text.splitlines()
    start = lines.index(heading) + 1
    end = next((i for i in range(start, len(lines)) if lines[i].startswith("## ")), len(lines))
    return lines[start:end]


def assert_same_list(listed, where):
    names = catalog()
    duplicates = sorted({n for n in listed if listed.count(n) > 1})
    assert not duplicates, f"{where} lists {duplicates} more than once"
    missing = [n for n in names if n not in listed]
    extra = [n for n in listed if n not in names]
    assert not missing and not extra, (f"{where} must list exactly the scenarios of scenarios/catalog.def: "
                                       f"missing {missing}, not in the catalog {extra}")


def test_readme_table_lists_the_catalog():
    rows = [l for l in section(read("README.md"), "## Scenarios") if l.startswith("| `")]
    listed = [re.match(r"\| `([^`]+)`", l).group(1) for l in rows]
    assert_same_list(listed, "README.md's scenario table")


def test_exercises_page_has_a_section_per_scenario():
    listed = re.findall(r"^## ([a-z0-9_]+) \(", read("docs/user/exercises.md"), re.M)
    assert_same_list(listed, "docs/user/exercises.md's sections (## NAME (seed))")


def load_check_all():
    spec = importlib.util.spec_from_file_location("check_all", os.path.join(DERIVATIONS, "check_all.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_check_all_runs_every_derivation():
    found = load_check_all().scripts()
    run = [script for script, _ in found]
    present = sorted(os.path.basename(p) for p in glob.glob(os.path.join(DERIVATIONS, "*.py"))
                     if os.path.basename(p) not in HELPERS)
    assert present, "no derivation script in docs/derivations/"
    not_run = [p for p in present if p not in run]
    assert not not_run, (f"docs/derivations/check_all.py does not run {not_run}: a derivation is named after a "
                         f"scenario of scenarios/catalog.def")
    for script, test in found:
        name = script[:-len(".py")]
        assert test == f"scenarios/{name}/{name}_test.cc", f"{script}: test file {test}"
        assert os.path.isfile(os.path.join(ROOT, test)), f"{script} derives the figures of {test}, which is missing"


def test_seed_answers_names_only_catalog_scenarios():
    names = set(catalog())
    text = read("docs/seed-answers.yaml")
    lines = [l for l in text.splitlines() if not l.lstrip().startswith("#")]
    keyed = [i for i, l in enumerate(lines) if re.match(r"\s*(- )?scenarios:", l)]
    assert keyed, "docs/seed-answers.yaml names no scenarios"
    named = []
    for i in keyed:
        m = re.match(r"\s*(- )?scenarios:\s*\[(.*)\]\s*$", lines[i])
        assert m, f"docs/seed-answers.yaml line '{lines[i].strip()}': expected a flow list, scenarios: [a, b]"
        named += [n.strip().strip("'\"") for n in m.group(2).split(",") if n.strip()]
    unknown = sorted(set(named) - names)
    assert not unknown, f"docs/seed-answers.yaml names scenarios that are not in scenarios/catalog.def: {unknown}"


def without_code(text, inline=True):
    """The text's lines with fenced code blocks blanked, and inline code spans too (links in code are not
    links) unless `inline` is false."""
    out, fenced = [], False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            out.append("")
            continue
        out.append("" if fenced else re.sub(r"(`+).*?\1", "", line) if inline else line)
    return out


def slug(heading):
    """GitHub's anchor of a heading: lower case, markup and punctuation dropped, spaces to '-'."""
    text = re.sub(r"[`*]|\[([^\]]*)\]\([^)]*\)", lambda m: m.group(1) or "", heading.strip().lower())
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path):
    seen, result = {}, set()
    for line in without_code(read(path), inline=False):
        m = re.match(r"#{1,6} (.*)", line)
        if m:
            base = slug(m.group(1))
            n = seen.get(base, 0)
            seen[base] = n + 1
            result.add(base if n == 0 else f"{base}-{n}")
    return result


def test_relative_links_resolve():
    broken = []
    for doc in doc_files():
        for number, line in enumerate(without_code(read(doc)), 1):
            for target in re.findall(r"!?\[[^\]]*\]\(([^)\s]+)\)", line):
                if re.match(r"[a-z]+:", target):  # https:, mailto:
                    continue
                path, _, anchor = target.partition("#")
                resolved = os.path.normpath(os.path.join(os.path.dirname(doc), path)) if path else doc
                if not os.path.exists(os.path.join(ROOT, resolved)):
                    broken.append(f"{doc}:{number}: {target} ({resolved} does not exist)")
                elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                    broken.append(f"{doc}:{number}: {target} (no heading '#{anchor}' in {resolved})")
    assert not broken, "broken links:\n" + "\n".join(broken)


def test_controller_example_is_the_one_the_suite_compiles():
    test = read("tests/core/readme_example_test.cc")
    begin, end = "// --- README example begins ---\n", "// --- README example ends ---"
    compiled = test[test.index(begin) + len(begin):test.index(end)].strip("\n")
    page = read("docs/user/own-controller.md")
    blocks = re.findall(r"^```cpp\n(.*?)^```$", page, re.M | re.S)
    assert len(blocks) == 1, f"docs/user/own-controller.md has {len(blocks)} cpp blocks, expected the one example"
    assert blocks[0].strip("\n") == compiled, ("docs/user/own-controller.md's controller example differs from the one "
                                               "tests/core/readme_example_test.cc compiles: keep them the same")
