"""`python -m whip ARGS`: the bundled command-line program, as the `whip` console command."""
from ._cli import main

main()
