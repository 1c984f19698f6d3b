"""The README's two commands are the ones CI and users run."""

import re

from .conftest import REPO


def _commands():
    text = (REPO / "README.md").read_text()
    return re.findall(r"```bash\n(python3 -m venv .*?)\n```", text)


def test_ci_runs_the_readme_test_command():
    demo, tests = _commands()[:2]
    assert "pytest" in tests and "dcfsim run experiments/configs/imav2017.yaml" in demo
    assert tests in (REPO / ".ci" / "run").read_text().splitlines()


def test_readme_demo_config_exists():
    demo = _commands()[0]
    cfg = re.search(r"dcfsim run (\S+)", demo).group(1)
    assert (REPO / cfg).is_file()


def test_the_docs_link_only_to_files_in_the_repository():
    """Every relative link of the README, docs/ and aircraft/README.md names a file of the repository (a
    user's clone has nothing beside it), and nothing cites the development workspace."""
    import re

    docs = [REPO / "README.md", REPO / "aircraft" / "README.md", REPO / "aircraft" / "SOURCES.md",
            *sorted((REPO / "docs").glob("*.md"))]
    for doc in docs:
        text = doc.read_text()
        assert "shared/reference" not in text and "../shared" not in text, doc.name
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
            if "://" in target:
                continue
            assert (doc.parent / target).resolve().exists(), (doc.name, target)
