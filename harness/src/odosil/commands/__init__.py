"""One module per ``odosil`` sub-command: its checks of the command line, the call into the
layers below and what it prints. ``odosil.cli`` builds the parser and imports only the module
of the command that runs, so that ``odosil --version`` and ``odosil COMMAND --help`` load none
of them (nor numpy, PyYAML, the pipeline ...)."""

__all__ = ["bench", "campaign", "falsify", "replay", "run", "scenario_reference", "validate",
           "vectors"]
