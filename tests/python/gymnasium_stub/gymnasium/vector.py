import enum


class AutoresetMode(enum.Enum):
    NEXT_STEP = "NextStep"
    SAME_STEP = "SameStep"
    DISABLED = "Disabled"


class VectorEnv:
    metadata = {}
    render_mode = None
    closed = False
    _np_random = None
    _np_random_seed = None

    def step(self, actions):
        raise NotImplementedError
