"""Structure of the reproduction report's HTML: links resolve, headers carry units, tables stay narrow.

Built from synthetic inputs (no FMU run): the checks are about the page, not the numbers.
"""

import pathlib
import re
from html.parser import HTMLParser

import pandas as pd
from hydropneumatic_repro import report


class _Page(HTMLParser):
    """Collects ids, internal links and, per table, the widest row (cells, colspans counted)."""

    def __init__(self):
        super().__init__()
        self.ids, self.links, self.widths, self.headers = set(), [], [], []
        self._row = None
        self._th = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "a" and a.get("href", "").startswith("#"):
            self.links.append(a["href"][1:])
        if tag == "table":
            self.widths.append(0)
        if tag == "tr":
            self._row = 0
        if tag in ("td", "th") and self._row is not None:
            self._row += int(a.get("colspan", 1))
        if tag == "th":
            self._th = ""

    def handle_data(self, data):
        if self._th is not None:
            self._th += data

    def handle_endtag(self, tag):
        if tag == "tr" and self._row is not None:
            self.widths[-1] = max(self.widths[-1], self._row)
            self._row = None
        if tag == "th":
            self.headers.append(self._th.strip())
            self._th = None


def _parse(text: str) -> _Page:
    p = _Page()
    p.feed(text)
    return p


class _FakeBump:
    def ratios(self):
        keys = [
            f"{ch}_{q}"
            for ch in ("bounce", "bounce_acceleration", "pitch", "pitch_acceleration", "wheel1", "wheel3", "wheel5")
            for q in ("peak", "ratio", "t_peak", "settling")
        ]
        return {k: 1.0 for k in keys} | {"max_arm_rotation": 0.5}


def test_every_figure_of_the_contents_has_its_section():
    fig5, fig6 = ["5.1", "5.2"], ["6.1"]
    page = report.toc_html(fig5, fig6, True) + "".join(
        report.section_html(n, f"img/fig{n}.png", []) for n in fig5 + fig6
    )
    for h2 in (
        "summary",
        "glossary",
        "qualifiers",
        "numbers",
        "ch5",
        "ch6",
        "ride",
        "runtime",
        "num-static",
        "num-sweeps",
        "num-shocks",
        "num-vehicle",
        "num-bumps",
    ):
        page += f"<h2 id='{h2}'></h2>"
    p = _parse(page)
    missing = [link for link in p.links if link not in p.ids]
    assert not missing, missing
    assert {f"fig{n}" for n in fig5 + fig6} <= set(p.links)


def test_bump_matrix_is_transposed_one_narrow_table_per_speed():
    bumps = {
        (c, r, v): _FakeBump()
        for c in ("conventional", "HP_equilibrium", "HP_thesis_A5")
        for r in (0.2032, 0.3048)
        for v in (4.17, 6.94)
    }
    p = _parse(report.bump_matrix_html(bumps))
    assert len(p.widths) == 2  # one table per speed
    assert max(p.widths) == 1 + 3 * 2  # quantity column + configurations x radii
    text = report.bump_matrix_html(bumps)
    labels = re.findall(r"<tr><td class='l'>([^<]+)</td>", text)
    assert labels and all(re.search(r"\([^)]+\)$", lab) for lab in labels), labels  # every quantity names its unit


def test_shock_and_resonance_headers_name_their_units():
    cols = [
        "peak_SDR",
        "t_peak_SDR",
        "peak_SAR",
        "t_peak_SAR",
        "peak_SVR",
        "settling_time",
        "f_DTR_compression",
        "peak_DTR_expansion",
        "DTR_c_10Hz",
        "beta_ratio",
        "K_eq",
        "C_eq",
    ]
    p = _parse(report.table_html(pd.DataFrame([[1.0] * len(cols)], columns=cols)))
    assert len(p.headers) == len(cols)
    assert all(re.search(r"\((?:s|Hz|N/m|N s/m|dimensionless[^)]*)\)$", h) for h in p.headers), p.headers


def test_links_to_notes_and_documents():
    links = report.Links(pathlib.Path(__file__).resolve().parents[2] / "target" / "reproduction")
    links.claim_figure["C5.1"] = "5.1"
    out = links.linkify("C5.1 reads N9; see docs/strut-model.md")
    assert "href='../../docs/thesis-misprints.md'>N9</a>" in out
    assert "href='../../docs/strut-model.md'>docs/strut-model.md</a>" in out
    assert "href='#fig5.1'>C5.1</a>" in out
