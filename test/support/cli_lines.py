# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""`rotation-control ...` command lines written in Markdown pages, checked against the real parser.

Shared by test/test_docs.py (the README's usage lines) and test/test_measurement_pages.py (the
reproducing commands of docs/measurements/): one place that knows how a page's command line maps
onto :func:`rotation_control.cli.build_parser`.
"""
import argparse
import contextlib
import io
import re
import shlex

PROGRAMS = ('rotation-control', '.venv/bin/rotation-control', '.ci/bootstrap')
FENCE = re.compile(r'^(```|~~~)([\w-]*)\n(.*?)^\1', re.S | re.M)
SHELL_FENCES = ('', 'bash', 'sh', 'shell', 'console')
#: a word that stands for a value the reader fills in (NAME, SIM, ...) or elided options
PLACEHOLDER = re.compile(r'^(\.\.\.|…|\[.*|[A-Z][A-Z_|.]*[A-Z](\|.*)?)$')


def subparser(parser, name):
    """The sub-parser `name` of `parser` (a subcommand, or a benchmark of `bench`)."""
    for action in parser._actions:     # argparse has no public accessor for its sub-parsers
        if isinstance(action, argparse._SubParsersAction):
            return action.choices[name]
    raise KeyError(name)


def _choices(parser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices
    return {}


def options_of(parser, words):
    """The option strings the command `words` (after the program name) may use.

    Those of its subcommand's parser; for ``bench NAME`` that benchmark's, for ``bench`` with a
    placeholder instead of a name, any benchmark's.
    """
    sub = subparser(parser, words[0])
    benchmarks = _choices(sub)
    if not benchmarks:
        return set(sub._option_string_actions)
    if len(words) > 1 and words[1] in benchmarks:
        return set(benchmarks[words[1]]._option_string_actions)
    return {o for bench in benchmarks.values() for o in bench._option_string_actions}


def unknown_options(parser, words):
    """The ``--options`` of the command `words` (after the program name) its parser does not have."""
    used = {o for w in words for o in re.findall(r'(?<![\w-])(--[a-z][a-z-]*)', w)}   # [--opt X]
    return used - options_of(parser, words)


def is_template(words):
    """True if `words` has a placeholder (``NAME``, ``...``, ``[--opt X]``): a usage line."""
    return any(PLACEHOLDER.match(w) for w in words)


def parse_error(parser, words):
    """The parser's error message for `words` (after the program name), or None if it parses."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            parser.parse_args(words)
        except SystemExit as exc:
            return err.getvalue().strip() or f'exit {exc.code}'
    return None


def _shell_commands(block):
    """The commands of a shell code block: backslash continuations and open quotes joined."""
    commands, buffer = [], ''
    for line in block.splitlines():
        buffer = f'{buffer} {line.strip()}' if buffer else line.strip()
        if buffer.endswith('\\'):
            buffer = buffer[:-1]
            continue
        try:
            shlex.split(buffer, comments=True)
        except ValueError:     # a quote still open: the command goes on on the next line
            continue
        if buffer:
            commands.append(buffer)
        buffer = ''
    return commands + ([buffer] if buffer else [])


def _strip_program(words, variables):
    """The words after the program name if `words` runs rotation-control, else None."""
    words = [w for word in words for w in
             (shlex.split(variables[word[1:]]) if word.startswith('$') and word[1:] in variables
              else [word])]
    while words and re.match(r'^[A-Za-z_]\w*=', words[0]):       # VAR=value prefixes
        words = words[1:]
    if words[:1] == ['nice']:
        words = words[3:] if words[1:2] == ['-n'] else words[1:]
    if words[:3] in (['python', '-m', 'rotation_control.cli'],
                     ['.venv/bin/python', '-m', 'rotation_control.cli']):
        return words[3:]
    if words[:1] == ['.ci/bootstrap'] and words[1:2] == ['test']:
        return None                      # `.ci/bootstrap test ...` runs pytest
    if words and words[0] in PROGRAMS and len(words) > 1:
        return words[1:]
    return None


def command_lines(text):
    """[(kind, line, words)] of the `rotation-control` command lines of a Markdown page.

    `kind` is ``'code'`` for a line of a shell code block (fenced, or indented by four spaces) and
    ``'inline'`` for an inline code span; `words` are the arguments after the program name (shell
    variables assigned earlier in the same block expanded, ``nice -n N`` and ``VAR=value`` prefixes
    dropped, comments removed).
    """
    blocks = [body for _, lang, body in FENCE.findall(text) if lang in SHELL_FENCES]
    rest = FENCE.sub('', text)
    blocks += [re.sub(r'^ {4}', '', m.group(0), flags=re.M)
               for m in re.finditer(r'(?:(?<=\n\n)|^)(?: {4}.*\n?)+', rest)]
    out = []
    for block in blocks:
        variables = {}
        for line in _shell_commands(block):
            try:
                words = shlex.split(line, comments=True)
            except ValueError:
                words = line.split()
            if len(words) == 1 and re.match(r'^[A-Za-z_]\w*=', words[0]):
                name, value = words[0].split('=', 1)
                variables[name] = value
                continue
            args = _strip_program(words, variables)
            if args is not None:
                out.append(('code', line, args))
    inline = re.sub(r'^ {4}.*$', '', rest, flags=re.M)
    for span in re.findall(r'`([^`]+)`', inline):
        line = ' '.join(span.split())
        try:
            words = shlex.split(line)
        except ValueError:
            words = line.split()
        args = _strip_program(words, {})
        if args is not None:
            out.append(('inline', line, args))
    return out
