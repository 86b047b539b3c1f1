"""Class models: Laplace smoothing, the voting threshold, halving past the cap, the calibrated prior."""

import numpy as np

from vdsg.senses.eye.classes import BINS, ClassModels, ModelSettings, Seen


def test_laplace_smoothing_with_alpha_one():
    m = ClassModels(ModelSettings(alpha=1.0))
    m.add(Seen.WALL, np.array([3, 3, 3, 5]))
    p = m.probability(Seen.WALL)
    assert np.isclose(p.sum(), 1.0)
    assert np.isclose(p[3], (3 + 1) / (4 + BINS))
    assert np.isclose(p[7], 1 / (4 + BINS)), "an unseen bin keeps α/(N + αB)"
    assert np.allclose(np.exp(m.log_likelihood()[Seen.WALL]), p)


def test_a_class_votes_only_once_it_has_enough_samples():
    m = ClassModels(ModelSettings(min_samples=10))
    m.add(Seen.ENEMY, np.zeros(9, dtype=int))
    assert not m.votes()[Seen.ENEMY]
    m.add(Seen.ENEMY, np.zeros(1, dtype=int))
    assert m.votes()[Seen.ENEMY]
    assert not m.votes()[Seen.PICKUP]


def test_non_voters_explain_every_bin_uniformly():
    m = ClassModels(ModelSettings(min_samples=10, evidence_temper=2.0))
    m.add(Seen.WALL, np.full(50, 4))
    ev = m.evidence()
    assert np.allclose(ev[Seen.DOOR], -np.log(BINS) / 2.0)
    assert np.allclose(ev[Seen.WALL], m.log_likelihood()[Seen.WALL] / 2.0)


def test_histograms_are_halved_past_the_cap_so_new_lighting_takes_over():
    m = ClassModels(ModelSettings(cap=1000.0))
    m.add(Seen.FLOOR, np.full(900, 10))  # the old level's floor
    assert m.samples(Seen.FLOOR) == 900
    m.add(Seen.FLOOR, np.full(900, 20))  # the new level's floor, differently lit
    assert m.samples(Seen.FLOOR) <= 1000
    assert np.isclose(m.counts[Seen.FLOOR, 10], 450) and np.isclose(m.counts[Seen.FLOOR, 20], 450)
    m.add(Seen.FLOOR, np.full(900, 20))
    assert m.counts[Seen.FLOOR, 20] > 2 * m.counts[Seen.FLOOR, 10]


def test_column_prior_counts_teacher_labels():
    m = ClassModels(ModelSettings(calibration_rate=1.0))
    m.add_columns(np.array([Seen.WALL] * 9 + [Seen.ENEMY] + [-1] * 4))
    prior = np.exp(m.log_prior())
    assert prior[Seen.WALL] > prior[Seen.ENEMY] > prior[Seen.PICKUP] > 0
    assert np.isclose(prior[[Seen.WALL, Seen.DOOR, Seen.ENEMY, Seen.PICKUP]].sum(), 1.0)
    assert prior[Seen.CEILING] == 0.0, "ceiling and floor are never a column's label"
    assert np.allclose(m.column_prior(), m.log_prior() + m.calibration)


def test_calibration_is_a_logistic_step_toward_the_teacher():
    m = ClassModels(ModelSettings(calibration_rate=1.0))
    teacher = np.array([int(Seen.WALL)] * 8)
    scores = np.zeros((4, 8))  # wall, door, enemy, pickup all equally likely to the eye
    scores[2] = 1.0  # …enemy a little likelier
    m.calibrate(teacher, scores)
    assert m.calibration[Seen.WALL] > 0 > m.calibration[Seen.ENEMY]
    assert np.isclose(m.calibration[[Seen.WALL, Seen.DOOR, Seen.ENEMY, Seen.PICKUP]].sum(), 0.0)
    p_wall = 1 / (3 + np.e)
    assert np.isclose(m.calibration[Seen.WALL], 1 - p_wall), "Σ (1[teacher = wall] − p_wall) / C"
    scores[3] = -np.inf  # pickup does not vote: it gets no offset
    m2 = ClassModels(ModelSettings(calibration_rate=1.0))
    m2.calibrate(teacher, scores)
    assert m2.calibration[Seen.PICKUP] == 0.0
    m2.calibrate(np.full(8, -1), scores)  # no column named: nothing to fit
