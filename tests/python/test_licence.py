"""LICENSE is the BSD 3-Clause licence and CITATION.cff (1.2.0) cites the software and the paper."""
import yaml


def test_licence_is_bsd_3_clause(repo):
    text = (repo / "LICENSE").read_text()
    assert text.startswith("BSD 3-Clause License\n")
    assert "Copyright (c) 2026, The shockchain developers" in text
    for clause in ("Redistributions of source code must retain", "Redistributions in binary form must reproduce",
                   "Neither the name of the copyright holder", 'THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"'):
        assert clause in text, clause


def test_citation_cff(repo):
    cff = yaml.safe_load((repo / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0"
    assert cff["type"] == "software" and cff["license"] == "BSD-3-Clause"
    for key in ("message", "title", "authors", "version"):  # the keys CFF 1.2.0 requires, and the version
        assert cff[key], key
    paper = [r for r in cff["references"] if r.get("doi") == "10.1155/2011/123695"]
    assert len(paper) == 1 and paper[0]["type"] == "article"
    assert paper[0]["journal"] == "Advances in Acoustics and Vibration" and paper[0]["year"] == 2011
    assert [a["family-names"] for a in paper[0]["authors"]] == ["Shoaib", "Kari"]
    assert "123695" in paper[0]["notes"] and "paper" in cff["message"]
