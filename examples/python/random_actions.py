"""The Gymnasium loop on vsgrasp.Env with random actions (the arm flails; nothing is grasped):

    PYTHONPATH=build/python python3 examples/python/random_actions.py --steps 200
"""

import argparse

import vsgrasp


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="assets/scenarios/paper.yaml")
    p.add_argument("--steps", type=int, default=200)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    with vsgrasp.Env(a.scenario) as env:
        obs, info = env.reset(seed=a.seed)
        found = 0
        for _ in range(a.steps):
            action = env.action_space.sample()
            action[5] = 0.0  # keep the gripper open
            obs, reward, terminated, truncated, info = env.step(action)
            found += int(obs["face_found"])
            if terminated or truncated:
                print(f"episode {info['episode']} ended: {info['outcome']} ({info['reason']})")
                obs, info = env.reset()
        print(f"{a.steps} steps, face found in {found}; image {obs['image'].shape}, "
              f"cube at {info['ground_truth']['cube_position_m'].round(3)} m (ground truth)")


if __name__ == "__main__":
    main()
