"""vsgrasp.Env: the Gymnasium API, determinism, bounds, the copy-free image, errors, close()."""

import numpy as np
import pytest

import vsgrasp


def rollout(env, seed, steps, rng_seed=5):
    rng = np.random.default_rng(rng_seed)
    obs, _ = env.reset(seed=seed)
    frames = [(obs["image"].copy(), obs["corners_px"].copy(), obs["q_rad"].copy())]
    for _ in range(steps):
        a = np.append(rng.uniform(-0.3, 0.3, 5) * env.action_space.high[:5], 0.0)
        obs, *_ = env.step(a)
        frames.append((obs["image"].copy(), obs["corners_px"].copy(), obs["q_rad"].copy()))
    return frames


def test_reset_step_follow_gymnasium(paper):
    with vsgrasp.Env(paper) as env:
        obs, info = env.reset(seed=3)
        assert set(obs) == set(env.observation_space.keys())
        assert obs["image"].shape == (env._core.height, env._core.width, 3) and obs["image"].dtype == np.uint8
        out = env.step(np.zeros(6))
        assert len(out) == 5
        obs, reward, terminated, truncated, info = out
        assert reward == 0.0 and not terminated and not truncated
        assert info["phase"] == "approach" and info["episode"] == 0 and info["seed"] == 3
        # ground truth only in info, labelled
        assert "ground_truth" in info and "cube_position_m" in info["ground_truth"]
        assert not any("cube" in k or "true" in k for k in obs)


def test_np_random_and_unwrapped_as_gymnasium_has_them(paper):
    with vsgrasp.Env(paper) as env:
        assert env.unwrapped is env
        env.reset(seed=7)
        a = env.np_random.uniform(size=3)
        env.reset(seed=7)
        assert np.array_equal(a, env.np_random.uniform(size=3))  # reset(seed=S) seeds it
        assert isinstance(env.np_random, np.random.Generator)
    assert all(f.__doc__ for f in (vsgrasp.Env.reset, vsgrasp.Env.step, vsgrasp.Env.render, vsgrasp.Env.close,
                                   vsgrasp.run, vsgrasp.train, vsgrasp.load_results))


def test_the_package_ships_its_type_hints():
    import pathlib
    package = pathlib.Path(vsgrasp.__file__).parent
    assert (package / "py.typed").is_file() and (package / "_vsgrasp.pyi").is_file()


def test_same_seed_same_observations(paper):
    with vsgrasp.Env(paper) as env:
        a = rollout(env, 7, 30)
        b = rollout(env, 7, 30)
    for (ia, ca, qa), (ib, cb, qb) in zip(a, b):
        assert np.array_equal(ia, ib) and np.array_equal(ca, cb) and np.array_equal(qa, qb)


def test_episode_k_is_run_episode_k(paper):
    # reset(seed=S) then reset(): episode 1 of base seed S, drawn as `vsgrasp run --seed S` draws it
    with vsgrasp.Env(paper) as env:
        env.reset(seed=4)
        _, info = env.reset()
        assert info["episode"] == 1 and info["seed"] == 4


def test_every_observation_within_its_space(paper):
    with vsgrasp.Env(paper) as env:
        env.action_space.seed(1)
        obs, _ = env.reset(seed=2)
        for i in range(400):
            for key, space in env.observation_space.spaces.items():
                assert space.contains(obs[key]), (i, key, obs[key])
            a = env.action_space.sample()
            a[5] = 0.0
            assert env.action_space.contains(a)
            obs, _, terminated, truncated, _ = env.step(a)
            if terminated or truncated:
                obs, _ = env.reset()


@pytest.mark.parametrize("seed", [3, 4, 9])
def test_random_actions_keep_every_joint_within_table_1(paper, seed):
    # action_space.sample() reverses joints at full speed every frame and drives the fingers onto the
    # table: the simulator's speed stops hold every joint to Table 1 (+0.5 %, docs/sim.md), and so every
    # observation stays in its space
    with vsgrasp.Env(paper) as env:
        table1 = env._core.max_speed_radps
        env.action_space.seed(seed)
        obs, _ = env.reset(seed=seed)
        worst = np.zeros(5)
        for i in range(1500):
            a = env.action_space.sample()
            a[5] = 0.0
            obs, _, terminated, truncated, _ = env.step(a)
            assert env.observation_space.contains(obs), (i, obs["qdot_radps"], obs["q_rad"])
            worst = np.maximum(worst, np.abs(obs["qdot_radps"]) / table1)
            if terminated or truncated:
                obs, _ = env.reset()
    assert np.all(worst <= 1.005 + 1e-12), worst


def test_image_is_a_view_of_one_buffer(paper):
    with vsgrasp.Env(paper, render_mode="rgb_array") as env:
        obs, _ = env.reset(seed=1)
        address = obs["image"].__array_interface__["data"][0]
        assert not obs["image"].flags.writeable and not obs["image"].flags.owndata
        obs, *_ = env.step(np.zeros(6))
        assert obs["image"].__array_interface__["data"][0] == address  # no copy per frame
        assert np.shares_memory(env.render(), obs["image"])


def test_bad_actions_are_refused_with_the_field_and_range(paper):
    with vsgrasp.Env(paper) as env:
        env.reset(seed=1)
        with pytest.raises(ValueError, match=r"shape \(5,\)"):
            env.step(np.zeros(5))
        with pytest.raises(ValueError, match="dtype"):
            env.step(np.array(["a"] * 6))
        with pytest.raises(ValueError, match=r"joint speed target 3 \(joint3_elbow\).*not finite"):
            env.step(np.array([0, 0, np.nan, 0, 0, 0.0]))
        with pytest.raises(ValueError, match=r"joint speed target 1 \(joint1_waist\) = 9.*outside \["):
            env.step(np.array([9.0, 0, 0, 0, 0, 0]))
        with pytest.raises(ValueError, match=r"gripper"):
            env.step(np.array([0, 0, 0, 0, 0, 2.0]))
        env.step(np.zeros(6))  # the episode goes on


def test_bad_scenario_value_names_the_key(paper):
    with pytest.raises(ValueError, match="motion.speed_mps"):
        vsgrasp.Env(paper, **{"motion.speed_mps": 5.0})


def test_close_frees_the_context_and_a_second_env_works(paper):
    env = vsgrasp.Env(paper)
    obs, _ = env.reset(seed=1)
    kept = obs["image"]
    env.close()
    with pytest.raises(RuntimeError, match="closed"):
        env.step(np.zeros(6))
    assert kept.shape[2] == 3 and int(kept.sum()) > 0  # an observation kept stays readable
    with vsgrasp.Env(paper) as second:
        obs, _ = second.reset(seed=1)
        assert np.array_equal(obs["image"], kept)


def test_override_keys_with_dunder(paper):
    with vsgrasp.Env(paper, motion__speed_mps=0.02) as env:
        env.reset(seed=1)
        for _ in range(60):
            _, _, _, _, info = env.step(np.zeros(6))
        speed = np.linalg.norm(info["ground_truth"]["cube_velocity_mps"][:2])
        assert speed == pytest.approx(0.02, rel=0.05)


def rss_mb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0


@pytest.mark.slow
def test_a_thousand_reset_step_cycles_keep_memory(paper):
    with vsgrasp.Env(paper) as env:
        for _ in range(20):  # warm-up: allocator pools, the renderer's buffers
            env.reset(seed=1)
            env.step(np.zeros(6))
        start = rss_mb()
        for i in range(1000):
            env.reset(seed=i)
            env.step(np.zeros(6))
        grown = rss_mb() - start
    print(f"resident memory after 1000 reset/step cycles: {grown:+.1f} MB")
    assert grown < 20.0
