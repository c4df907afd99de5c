"""vsgrasp.Env's observation modes (rgb, corners, the privileged state) and reward modes (sparse, dense)."""

import numpy as np
import pytest

import vsgrasp
from vsgrasp.rewards import DenseRewardWeights


def actions(env, steps, seed=5):
    rng = np.random.default_rng(seed)
    return [np.append(rng.uniform(-0.3, 0.3, 5) * env.action_space.high[:5], 0.0) for _ in range(steps)]


def rollout(paper, steps=40, seed=6, **kwargs):
    """Observations and infos of `steps` seeded actions from episode 0 of `seed`."""
    with vsgrasp.Env(paper, **kwargs) as env:
        obs, info = env.reset(seed=seed)
        out = [(obs, info, 0.0)]
        for a in actions(env, steps):
            obs, reward, terminated, truncated, info = env.step(a)
            out.append(({k: np.copy(v) for k, v in obs.items()}, info, reward))
            if terminated or truncated:
                break
    return out


@pytest.mark.parametrize("mode", ["rgb", "corners", "state"])
def test_every_observation_within_its_space_in_every_mode(paper, mode):
    with vsgrasp.Env(paper, obs_mode=mode) as env:
        env.action_space.seed(1)
        obs, info = env.reset(seed=2)
        assert set(obs) == set(env.observation_space.keys())
        assert info["obs_mode"] == mode and info["privileged"] == (mode == "state")
        for i in range(300):
            assert env.observation_space.contains(obs), (i, {k: v for k, v in obs.items()
                                                             if not env.observation_space[k].contains(v)})
            a = env.action_space.sample()
            a[5] = 0.0
            obs, _, terminated, truncated, _ = env.step(a)
            if terminated or truncated:
                obs, _ = env.reset()


def test_corners_mode_is_the_rgb_mode_without_the_image(paper):
    rgb, corners = rollout(paper), rollout(paper, obs_mode="corners")
    assert "image" not in corners[0][0] and len(rgb) == len(corners)
    for (a, _, _), (b, _, _) in zip(rgb, corners):
        for key in b:
            assert np.array_equal(a[key], b[key]), key


def test_state_mode_is_the_same_physics_without_render_or_perception(paper):
    rgb, state = rollout(paper), rollout(paper, obs_mode="state")
    assert len(rgb) == len(state)
    for (a, info_a, _), (b, info_b, _) in zip(rgb, state):
        assert np.array_equal(a["q_rad"], b["q_rad"]) and np.array_equal(a["qdot_radps"], b["qdot_radps"])
        assert np.array_equal(b["cube_position_m"], info_a["ground_truth"]["cube_position_m"])
        assert info_b["privileged"] and info_b["face_status"] == "not_rendered"
        assert "corners_px" not in b and "image" not in b


def test_state_mode_renders_nothing(paper):
    with vsgrasp.Env(paper, obs_mode="state") as env:
        env.reset(seed=1)
        with pytest.raises(RuntimeError, match="no camera image"):
            env._core.image()
    with pytest.raises(ValueError, match="needs the camera"):
        vsgrasp.Env(paper, obs_mode="state", render_mode="rgb_array")


def test_dense_reward_is_the_weighted_sum_of_its_logged_terms(paper):
    weights = DenseRewardWeights(image=2.0, distance=0.5, grasp=1.0, lift=3.0, success=7.0)
    steps = rollout(paper, reward_mode="dense", reward_weights=vars(weights))
    sparse = rollout(paper)
    for (_, info, reward), (_, _, sparse_reward) in zip(steps[1:], sparse[1:]):
        terms = info["reward_terms"]
        assert set(terms) == {"image", "distance", "grasp", "lift", "success"}
        assert reward == pytest.approx(sum(getattr(weights, k) * v for k, v in terms.items()))
        assert terms["success"] == sparse_reward
        assert -1.0 <= terms["image"] <= 0.0 and terms["distance"] <= 0.0
    assert "reward_terms" not in sparse[1][1]


def test_dense_terms_read_the_truth_and_the_perception_output(paper):
    for obs, info, _ in rollout(paper, reward_mode="dense")[1:]:
        t, terms = info["ground_truth"], info["reward_terms"]
        assert terms["distance"] == pytest.approx(-np.linalg.norm(t["tcp_position_m"] - t["cube_position_m"]) / 0.1)
        assert (terms["image"] == -1.0) == (not obs["corners_visible"].any())
        assert terms["grasp"] == 0.0 and terms["lift"] == 0.0, "the fingers stay open"


def test_bad_modes_and_weights_are_refused(paper):
    with pytest.raises(ValueError, match="obs_mode 'pixels'"):
        vsgrasp.Env(paper, obs_mode="pixels")
    with pytest.raises(ValueError, match="reward_mode 'shaped'"):
        vsgrasp.Env(paper, reward_mode="shaped")
    with pytest.raises(ValueError, match="unknown term 'speed'"):
        vsgrasp.Env(paper, reward_mode="dense", reward_weights={"speed": 1.0})
    with pytest.raises(ValueError, match="only with reward_mode 'dense'"):
        vsgrasp.Env(paper, reward_weights={"lift": 1.0})


class KeysOfServoFrames(vsgrasp.ServoLaw):
    """The shipped image-Jacobian step as a ServoLaw, noting the keys of the frames it gets."""
    name = "keys_of_servo_frames"
    version = "1"
    keys = set()

    def command(self, s):
        KeysOfServoFrames.keys |= set(s)
        return s["ibvs_qdot_radps"]


def test_servo_actions_of_ibvs_itself_give_the_ibvs_episode(paper, tmp_path):
    with vsgrasp.Env(paper, action_mode="servo", obs_mode="corners") as env:
        obs, info = env.reset(seed=11)
        assert info["action_mode"] == "servo" and env.action_space.shape == (5,)
        steps = 0
        while True:
            assert env.observation_space.contains(obs)
            obs, reward, terminated, truncated, info = env.step(obs["ibvs_qdot_radps"])
            steps += 1
            if terminated or truncated:
                break
    ran = vsgrasp.run(paper, KeysOfServoFrames(), episodes=1, seed=11, out=tmp_path / "run", quiet=True)
    episode = vsgrasp.load_results(tmp_path / "run")[0]
    assert info["outcome"] == episode["outcome"] == "success" and reward == 1.0 and ran.successes == 1
    for key in ("sim_time_s", "time_to_grasp_s", "max_slip_m", "camera_frames", "median_tracking_err_px",
                "frames_per_stage"):
        assert info["result"][key] == episode[key], key
    assert steps == episode["servo_frames"]
    assert set(obs) == KeysOfServoFrames.keys, "the observation is what a ServoLaw gets"
    assert steps > 20


def test_servo_actions_stay_in_their_spaces_under_random_actions(paper):
    with vsgrasp.Env(paper, action_mode="servo", obs_mode="rgb") as env:
        env.action_space.seed(4)
        obs, _ = env.reset(seed=4)
        for i in range(200):
            assert env.observation_space.contains(obs), (i, [k for k, v in obs.items()
                                                             if not env.observation_space[k].contains(v)])
            obs, _, terminated, truncated, _ = env.step(env.action_space.sample())
            if terminated or truncated:
                obs, _ = env.reset()
        assert obs["image"].shape == env.observation_space["image"].shape


def test_servo_mode_refuses_what_it_cannot_do(paper):
    with pytest.raises(ValueError, match="action_mode 'servo' servoes on the camera"):
        vsgrasp.Env(paper, action_mode="servo", obs_mode="state")
    with pytest.raises(ValueError, match="action_mode 'joints'"):
        vsgrasp.Env(paper, action_mode="joints")
    with vsgrasp.Env(paper, action_mode="servo") as env:
        env.reset(seed=1)
        with pytest.raises(ValueError, match="expected 5 real numbers"):
            env.step(np.zeros(6))
        with pytest.raises(ValueError, match="joint1"):
            env.step(np.array([50.0, 0, 0, 0, 0]))
