"""The interfaces layer: the front ends (CLI, REPL, web, bench), each a thin shell over the layers below."""
