"""dm_control suite of the soft snake: ``load(domain_name="soft_snake", task_name=...)``.

Mirrors ``dm_control.suite``: ``load``, the constants ``TASKS_BY_DOMAIN``, ``ALL_TASKS`` and
the tag tuples ``BENCHMARKING`` (actions in [-1, 1], rewards in [0, 1]: every task),
``EXTRA``, ``REWARD_VIZ`` and ``NO_REWARD_VIZ``. See ``softsnake_mj.suite.soft_snake`` for the
tasks (swimming on water: ``swim``, ``swim_to_target``; crawling on dry ground: ``crawl``,
``crawl_to_target``), their actions, observations and rewards. dm_control is imported on first
``load`` only.
"""

from __future__ import annotations

DOMAIN_NAME = "soft_snake"
TASK_NAMES = ("swim", "swim_to_target", "crawl", "crawl_to_target")
TASKS_BY_DOMAIN = {DOMAIN_NAME: TASK_NAMES}
ALL_TASKS = tuple((DOMAIN_NAME, task) for task in TASK_NAMES)
# dm_control's tags: "benchmarking" tasks take actions in [-1, 1] and give rewards in [0, 1].
BENCHMARKING = ALL_TASKS
EXTRA = tuple(t for t in ALL_TASKS if t not in BENCHMARKING)
# Tasks whose scene carries the materials dm_control's reward visualisation blends.
REWARD_VIZ = ALL_TASKS
NO_REWARD_VIZ = tuple(t for t in ALL_TASKS if t not in REWARD_VIZ)


def load(
    domain_name: str = DOMAIN_NAME,
    task_name: str = "swim",
    task_kwargs: dict | None = None,
    environment_kwargs: dict | None = None,
    visualize_reward: bool = False,
):
    """A ``dm_control.rl.control.Environment`` of one soft-snake task.

    Args:
        domain_name: "soft_snake" (the only domain).
        task_name: one of ``TASK_NAMES``.
        task_kwargs: the task function's arguments (``random`` seed, ``time_limit`` [s],
            ``law`` "points"|"volume" (``WaterParams.model``) and ``water`` "law"|"native"
            (``MjcfOptions.water``) for the swim tasks, ``ground`` "law"|"native"
            (``MjcfOptions.ground``) and ``ground_params`` for the crawl tasks,
            ``links_per_module``, ``target_speed`` [body lengths/s],
            ``pressure_time_constant`` [s], ``action_units`` "normalized"|"bar",
            ``heading_range`` [rad] (swim, crawl), ``target_distance`` [m] (swim_to_target,
            crawl_to_target), ``params``, ``water_params`` (swim tasks), ``mjcf_options``
            (the model's other ``MjcfOptions`` fields, e.g. ``MjcfOptions.fast()``, the
            refined start included)).
        environment_kwargs: passed to ``control.Environment`` (``flat_observation``, ...).
        visualize_reward: colour the body and target by the reward (dm_control's materials
            "self", "effector", "target").
    """
    if domain_name != DOMAIN_NAME:
        raise ValueError(f"unknown domain {domain_name!r}; the only domain is {DOMAIN_NAME!r}")
    if task_name not in TASK_NAMES:
        raise ValueError(f"unknown task {task_name!r}; choose one of {TASK_NAMES}")
    from ..gl import choose_gl

    choose_gl()  # before dm_control picks its GL backend
    from .soft_snake import TASKS

    kwargs = dict(task_kwargs or {})
    if environment_kwargs is not None:
        kwargs["environment_kwargs"] = environment_kwargs
    env = TASKS[task_name](**kwargs)
    env.task.visualize_reward = bool(visualize_reward)
    return env
