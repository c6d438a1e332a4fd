"""The exceptions of windloads, carrying the C++ messages unchanged."""


class ConfigError(ValueError):
    """A config file (deck, span, wind, structure, DDS) that cannot be used, or a name not found.

    The message is the C++ one: ``FILE:LINE: key: problem`` for a bad file, or, for a name that
    is found nowhere, ``no deck named 'x' (looked in: A, B, ...)`` listing every place looked:
    beside the naming file (the current folder for a call from Python), each folder of
    ``$WINDLOADS_CONFIG_PATH``, the shipped configs.
    """


class ClientTimeout(TimeoutError):
    """A section did not answer a :class:`windloads.Client` call within its timeout.

    ``silent_sections`` lists the ids of the sections that did not answer; the message is the
    C++ client's (``step N iteration I: no answer after T s from section(s) ...``).
    """

    def __init__(self, message, silent_sections=()):
        super().__init__(message)
        self.silent_sections = list(silent_sections)

    def __str__(self):
        return self.args[0] if self.args else ""


# Shown as windloads.ConfigError in tracebacks, where users catch them.
ConfigError.__module__ = "windloads"
ClientTimeout.__module__ = "windloads"
