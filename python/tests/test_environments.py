"""Every ggk domain as a Gymnasium-style environment (ggk.make): the 5-tuple convention, seeds,
truncation, and the dynamics against numpy reimplementations of the published equations."""
import math

import numpy as np
import pytest

import ggk


def mountain_car_step(x, v, a):
    """Sutton and Barto (2018), section 10.1, written independently of ggk."""
    v = min(max(v + 0.001 * (a - 1) - 0.0025 * math.cos(3 * x), -0.07), 0.07)
    x = min(max(x + v, -1.2), 0.5)
    if x <= -1.2 and v < 0:
        v = 0.0
    return x, v, x >= 0.5


def test_mountain_car_steps_follow_the_equations_and_the_convention():
    env = ggk.make("mountain-car", seed=3)
    assert env.action_space.n == 3
    np.testing.assert_array_equal(env.observation_space.low, [-1.2, -0.07])
    np.testing.assert_array_equal(env.observation_space.high, [0.5, 0.07])
    obs, info = env.reset()
    assert info == {}
    assert -0.6 <= obs[0] < -0.4 and obs[1] == 0.0
    rng = np.random.default_rng(0)
    x, v = obs
    for _ in range(300):
        a = int(rng.integers(3))
        obs, reward, terminated, truncated, info = env.step(a)
        x, v, done = mountain_car_step(x, v, a)
        assert obs == pytest.approx([x, v], abs=1e-15)
        assert reward == -1.0 and terminated == done and not info["failed"]
        assert env.observation_space.contains(obs)
        if terminated or truncated:
            break


def test_observation_noise_has_the_stated_spread_and_keeps_samples_consistent():
    # mountain-car@observation=0.05: observations are the true state plus N(0, (0.05 range)^2),
    # clipped to the box; the start state is uniform in [-0.6, -0.4] with velocity 0, so the
    # velocity the first observation reports is pure noise (clipped at +-0.07).
    spread = 0.05 * (0.07 - -0.07)
    velocities = [ggk.make("mountain-car@observation=0.05", seed=s).reset()[0][1] for s in range(400)]
    assert abs(np.mean(velocities)) < 5 * spread / math.sqrt(400)
    assert abs(np.std(velocities) - spread) < 5 * spread / math.sqrt(2 * 400)
    env = ggk.make("mountain-car@observation=0.05", seed=2)
    samples = ggk.collect(env, episodes=5, steps=40, seed=2)
    s, s_next = samples.s, samples.s_next
    assert np.all(s >= env.observation_space.low) and np.all(s <= env.observation_space.high)
    for i in range(len(s) - 1):
        if not samples.terminal[i] and (i + 1) % 40:
            np.testing.assert_array_equal(s_next[i], s[i + 1])
    with pytest.raises(ValueError, match="observation"):
        ggk.make("mountain-car@observation=3")


def test_one_seed_determines_the_episodes_and_reset_restarts_the_stream():
    def run(env, seed):
        obs, _ = env.reset(seed=seed)
        out = [obs.copy()]
        for t in range(50):
            obs, *_ = env.step(t % 4)
            out.append(obs.copy())
        return np.array(out)

    a = run(ggk.make("puddle-world"), 8)
    b = run(ggk.make("puddle-world", seed=123), 8)
    c = run(ggk.make("puddle-world"), 9)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_episodes_are_truncated_and_ended_episodes_refuse_steps():
    env = ggk.make("inverted-pendulum", seed=1, max_episode_steps=5)
    assert env.max_episode_steps == 5
    env.reset()
    results = [env.step(1) for _ in range(5)]
    terminated = any(r[2] for r in results)
    assert terminated or results[-1][3]
    with pytest.raises(ValueError, match="reset"):
        env.step(1)
    with pytest.raises(ValueError, match="outside"):
        env.reset()
        env.step(3)


def test_finite_domains_observe_state_ids():
    chain = ggk.make("chain", seed=2)
    assert chain.observation_space.n == 50 and chain.action_space.n == 2
    state, _ = chain.reset()
    assert chain.observation_space.contains(state)
    moves = 0
    for _ in range(2000):
        nxt, reward, terminated, truncated, _ = chain.step(1)
        assert abs(nxt - state) <= 1 and not terminated and not truncated
        assert reward == (1.0 if nxt + 1 in (10, 41) else 0.0)
        moves += nxt == min(state + 1, 49)
        state = nxt
    # Right succeeds with probability 0.9 (or stays at the end): far more than half the moves.
    assert moves > 1500


def test_collect_records_the_terminal_steps_of_a_ggk_environment():
    env = ggk.make("mountain-car", seed=5)
    samples = ggk.collect(env, episodes=20, steps=200, seed=5)
    assert samples.dimension == 2 and samples.num_actions == 3
    terminal = samples.terminal
    np.testing.assert_array_equal(terminal, samples.s_next[:, 0] >= 0.5)


def test_bad_specs_are_refused():
    with pytest.raises(ValueError, match="not understood"):
        ggk.make("mountain-cart")
    with pytest.raises(ValueError, match="max_episode_steps"):
        ggk.make("acrobot", max_episode_steps=0)


def test_a_state_scale_reaches_the_model_and_matches_the_command_line(tmp_path):
    """Learning from a ggk environment in box-scaled units: the model keeps the scale, takes states
    in the environment's units, and equals ggk lspi on the same samples (which scales by the box
    when it knows the domain)."""
    from conftest import run_ggk

    env = ggk.make("mountain-car", seed=1)
    samples = ggk.collect(env, episodes=20, steps=40, seed=2)
    box = env.observation_space.high - env.observation_space.low
    learned = ggk.lspi_continuous(samples, basis="ogk", kernels=10, sigma=0.2, seed=1,
                                  discretize="kmeans:30", gamma=0.95, state_scale=box)
    path = tmp_path / "model.json"
    learned.model.save(str(path))
    text = path.read_text()
    assert '"state_scale": [1.7' in text
    # The oracle: the same pipeline on samples divided by hand, without a scale.
    divided = ggk.ContinuousSampleSet(s=samples.s / box, a=samples.a, r=samples.r,
                                      s_next=samples.s_next / box, terminal=samples.terminal,
                                      num_actions=3)
    plain = ggk.lspi_continuous(divided, basis="ogk", kernels=10, sigma=0.2, seed=1,
                                discretize="kmeans:30", gamma=0.95)
    states = samples.s[:50]
    np.testing.assert_array_equal(learned.model.q(states), plain.model.q(states / box))
    csv = tmp_path / "samples.csv"
    samples.write_csv(str(csv))
    run_ggk("lspi", "--continuous-samples", csv, "--actions", 3, "--basis", "ogk", "--kernels", 10,
            "--sigma", 0.2, "--discretize", "kmeans:30", "--gamma", 0.95, "--seed", 1,
            "--model-out", tmp_path / "cli.json")
    # Without a domain the command line does not know the box: no scale, a different model.
    assert '"state_scale"' not in (tmp_path / "cli.json").read_text()


def test_the_papers_domains_are_environments_too(source):
    maze = ggk.make(f"maze:{source}/data/mazes/sutton.txt", seed=1, max_episode_steps=50)
    state, _ = maze.reset()
    assert maze.observation_space.contains(state) and maze.action_space.n == 4
    domain = ggk.load_domain(f"maze:{source}/data/mazes/sutton.txt")
    for _ in range(50):
        action = domain.allowed_actions(state)[0]
        state, reward, terminated, truncated, _ = maze.step(action)
        assert maze.observation_space.contains(state)
        if terminated or truncated:
            break
    assert terminated or truncated
    arm = ggk.make(f"arm:{source}/data/arm/paper.json", seed=1)
    assert arm.observation_space.n == 1606
    khepera = ggk.make(f"khepera:{source}/data/khepera/training.json", seed=1)
    obs, _ = khepera.reset()
    assert obs.shape == (8,) and khepera.observation_space.contains(obs)
    assert khepera.max_episode_steps == 150
    obs, reward, terminated, truncated, info = khepera.step(0)
    assert set(info) == {"failed"} and reward in (1.0, -2.0)
