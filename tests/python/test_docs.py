"""The example files that docs/python.md and docs/library.md show are the tested files, verbatim."""
import subprocess
import sys


def test_doc_copies_are_the_files(repo):
    r = subprocess.run([sys.executable, str(repo / "docs/sync_verbatim.py"), "--check",
                        str(repo / "docs/python.md"), str(repo / "docs/library.md")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_the_check_can_fail(repo, tmp_path):
    page = tmp_path / "page.md"
    page.write_text("<!-- verbatim: tests/python/test_oracle_example.py -->\n```python\nnot the file\n```\n")
    r = subprocess.run([sys.executable, str(repo / "docs/sync_verbatim.py"), "--check", str(page)],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "differs from the file" in r.stderr
