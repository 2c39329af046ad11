"""Environments written in Python: samples from any Gymnasium-style object, and learned models as
policies that act in the same environment. Gymnasium itself is not needed (numpy is imported
when used)."""
from ._ggk import ContinuousSampleSet


def _observation(value, where):
    """The observation of reset() (a bare observation or Gymnasium's (observation, info))."""
    import numpy as np

    if isinstance(value, tuple) and len(value) == 2 and isinstance(value[1], dict):
        value = value[0]
    obs = np.asarray(value, dtype=np.float64).reshape(-1)
    if obs.size == 0 or not np.all(np.isfinite(obs)):
        raise ValueError(f"collect: {where} returned the observation {value!r}: it must be a "
                         "non-empty vector of finite numbers")
    return obs


def _num_actions(env, num_actions):
    if num_actions is not None:
        n = int(num_actions)
    else:
        space = getattr(env, "action_space", None)
        n = getattr(space, "n", None)
        if n is None:
            raise ValueError("collect: the environment has no action_space.n; pass num_actions")
        n = int(n)
    if n < 1:
        raise ValueError(f"collect: {n} actions; a discrete environment has at least 1")
    return n


def collect(env, episodes, steps, seed, policy=None, num_actions=None):
    """Draws samples from `env`, any object with reset(seed=...) -> observation (or
    (observation, info)) and step(action) -> (observation, reward, terminated, truncated, info),
    the Gymnasium convention, with discrete actions 0..n-1 (n from env.action_space.n or
    num_actions) and observations as vectors.

    Episode e starts with env.reset(seed=seed + e) and runs at most `steps` steps, ending early
    when terminated or truncated. Actions are drawn uniformly from a numpy Generator seeded with
    `seed` (the paper's random walks), or chosen by `policy(observation) -> action` when given
    (for example a ggk.Policy). A terminated step is recorded as terminal (no bootstrap from its
    next state); a truncated one is not. Returns a ContinuousSampleSet for ggk.lspi_continuous."""
    import numpy as np

    episodes, steps, seed = int(episodes), int(steps), int(seed)
    if episodes < 1 or steps < 1:
        raise ValueError(f"collect: episodes = {episodes} and steps = {steps} must both be >= 1")
    n = _num_actions(env, num_actions)
    rng = np.random.default_rng(seed)
    s, a, r, s_next, terminal = [], [], [], [], []
    for episode in range(episodes):
        obs = _observation(env.reset(seed=seed + episode), "reset()")
        for _ in range(steps):
            action = int(policy(obs)) if policy is not None else int(rng.integers(n))
            if not 0 <= action < n:
                raise ValueError(f"collect: the policy chose action {action}, outside [0, {n})")
            result = env.step(action)
            if not isinstance(result, tuple) or len(result) != 5:
                raise ValueError("collect: step() must return (observation, reward, terminated, "
                                 f"truncated, info), not {result!r}")
            next_obs, reward, terminated, truncated, _ = result
            next_obs = _observation(next_obs, "step()")
            if next_obs.shape != obs.shape:
                raise ValueError(f"collect: step() returned a {next_obs.size}-d observation after "
                                 f"a {obs.size}-d one")
            reward = float(reward)
            if not np.isfinite(reward):
                raise ValueError(f"collect: step() returned the reward {reward}")
            s.append(obs)
            a.append(action)
            r.append(reward)
            s_next.append(next_obs)
            terminal.append(bool(terminated))
            obs = next_obs
            if terminated or truncated:
                break
    return ContinuousSampleSet(s=np.array(s), a=np.array(a, dtype=np.int64), r=np.array(r),
                               s_next=np.array(s_next), terminal=np.array(terminal),
                               num_actions=n)


class Policy:
    """A learned ContinuousModel (or a ContinuousResult) as a callable: policy(observation) ->
    the greedy action (an int), usable in the environment it was learned in, and as collect's
    policy."""

    def __init__(self, model):
        self.model = getattr(model, "model", model)

    def __call__(self, observation):
        import numpy as np

        obs = np.asarray(observation, dtype=np.float64).reshape(1, -1)
        return int(self.model.act(obs)[0])

    def __repr__(self):
        return f"<ggk.Policy over a {self.model.basis} model with {self.model.num_actions} actions>"


class Discrete:
    """The action space (and a finite domain's observation space) of a ggk environment: the
    integers 0..n-1, Gymnasium's Discrete without Gymnasium."""

    def __init__(self, n):
        self.n = int(n)
        self.shape = ()

    def contains(self, x):
        """Whether x is an integer in 0..n-1."""
        import operator

        try:
            return 0 <= operator.index(x) < self.n
        except TypeError:
            return False

    def __repr__(self):
        return f"Discrete({self.n})"


class Box:
    """The observation space of a continuous ggk environment: the box [low, high] of float64
    vectors, Gymnasium's Box without Gymnasium."""

    def __init__(self, low, high):
        import numpy as np

        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        self.shape = self.low.shape
        self.dtype = np.float64

    def contains(self, x):
        """Whether x is a vector of the box's shape inside [low, high]."""
        import numpy as np

        x = np.asarray(x, dtype=np.float64)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.tolist()}, {self.high.tolist()})"


class Env:
    """A ggk domain as an environment with the Gymnasium convention (ggk.make): reset(seed=None)
    -> (observation, info), step(action) -> (observation, reward, terminated, truncated, info).

    Finite domains (maze:, arm:, chain) observe the state id (observation_space Discrete(n));
    continuous ones (khepera:, mountain-car, puddle-world, inverted-pendulum, acrobot) observe the
    state vector (observation_space Box(low, high)). An episode is truncated after
    max_episode_steps steps (default: the domain's test length for continuous domains, none for
    finite ones). info carries "failed" for continuous steps (a collision, a fall). One seed
    determines every episode: make(spec, seed=s), or reset(seed=s) to restart the stream."""

    def __init__(self, spec, seed=0, goal="absorbing", max_episode_steps=None):
        from ._ggk import _Environment

        self._env = _Environment(str(spec), int(seed), str(goal), max_episode_steps)
        self.action_space = Discrete(self._env.num_actions)
        if self._env.discrete:
            self.observation_space = Discrete(self._env.num_states)
        else:
            low, high = self._env.bounds
            self.observation_space = Box(low, high)
        self.spec = self._env.spec
        self.max_episode_steps = self._env.max_episode_steps
        self.action_names = list(self._env.action_names)

    def reset(self, seed=None, options=None):
        """Starts an episode: (observation, info). A seed restarts the environment's stream; without
        one the stream goes on. `options` is accepted for Gymnasium's signature and unused."""
        return self._env.reset(seed=None if seed is None else int(seed))

    def step(self, action):
        """Takes `action`: (observation, reward, terminated, truncated, info). Raises ValueError
        for an action out of range or not allowed, and after the episode has ended."""
        return self._env.step(int(action))

    def close(self):
        """Nothing to release (Gymnasium's signature)."""

    def __repr__(self):
        return f"<ggk.Env {self.spec}: {self.observation_space}, {self.action_space}>"


def make(spec, seed=0, goal="absorbing", max_episode_steps=None):
    """The environment of a ggk domain spec, for example ggk.make("mountain-car", seed=1),
    ggk.make("maze:data/mazes/sutton.txt") or ggk.make("chain"); see Env."""
    return Env(spec, seed=seed, goal=goal, max_episode_steps=max_episode_steps)
