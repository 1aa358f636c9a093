"""The project's errors. ``InputError`` means bad input: the CLI prints it and exits 2."""


class InputError(Exception):
    """A user-supplied file or option is invalid. The message names the file and the problem."""


class MazeFormatError(InputError):
    """A maze file is malformed or describes a maze outside the format."""


class ParamsError(InputError):
    """A parameter (robot, controller, run) file or value is invalid."""


class FirmwareError(InputError):
    """A firmware cannot be loaded (no such file, no such class, it does not import)."""
