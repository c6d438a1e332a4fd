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


class ConfigWarning(UserWarning):
    """A config that loads but is likely to give nonsense, given through Python's ``warnings``.

    The message is the C++ config reader's, ``FILE:LINE: key: problem``: today a deck whose
    indicial function is ill-conditioned, ``indicial_functions.moment_alpha: ill-conditioned:
    Phi(0) = 1 - sum a_j = -3.397e+08, largest |a_j| = 4.011e+08 (beyond 100)`` (fast lags
    from a fit to derivatives with apparent-mass terms; a run that starts from rest multiplies
    its first input by Phi(0)), followed by one message saying what to do.  Once per deck load;
    ``warnings.simplefilter("error", windloads.ConfigWarning)`` makes it an exception.
    """


# Shown as windloads.ConfigError in tracebacks, where users catch them.
ConfigError.__module__ = "windloads"
ConfigWarning.__module__ = "windloads"
ClientTimeout.__module__ = "windloads"
