"""Pattern layer strings and their parsing."""

import pytest

from fogwind.coil.patterns import parse_pattern


@pytest.mark.parametrize(
    "name, layers, expected",
    [
        ("dipole", 6, "ABABAB"),
        ("quadrupole", 8, "ABBAABBA"),
        ("octupole", 8, "ABBABAAB"),
        ("reverse-quadrupole", 16, "ABBABAAB" * 2),
        ("reverse-octupole", 16, "ABBABAABBAABABBA"),
        ("orthocyclic", 3, "AAA"),
        ("ABBA", 4, "ABBA"),
        ("abbabaab", 16, "ABBABAAB" * 2),
    ],
)
def test_layer_strings(name, layers, expected):
    assert parse_pattern(name).layer_string(layers) == expected


def test_single_ended_patterns_fix_the_winding_type():
    assert parse_pattern("helical").winding_type == "helical"
    assert parse_pattern("orthocyclic").single_ended
    assert not parse_pattern("quadrupole").single_ended
    assert parse_pattern("quadrupole").winding_type is None


def test_reverse_octupole_is_the_octupole_and_its_reverse():
    ro = parse_pattern("reverse-octupole").period
    octu = parse_pattern("octupole").period
    swap = octu.translate(str.maketrans("AB", "BA"))
    assert ro == octu + swap
    assert parse_pattern("octupole").period == "ABBA" + "BAAB"


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("ABCA", "unknown pattern letter 'C' at position 3"),
        ("AAAA", "uses only one spool"),
        ("AAB", "2 A layers and 1 B layers"),
        ("BAAB", "must start with A"),
        ("spiral", "unknown pattern 'spiral'"),
    ],
)
def test_bad_patterns_name_the_problem(text, fragment):
    with pytest.raises(ValueError, match=fragment):
        parse_pattern(text)


def test_a_layer_string_may_end_in_a_partial_period():
    assert parse_pattern("quadrupole").layer_string(6) == "ABBAAB"
    assert parse_pattern("reverse-octupole").layer_string(3) == "ABB"
