#!/usr/bin/env python3
"""QDE's nuweb: a literate-programming tool compatible with nuweb 1.60.

Usage::

    nuweb.py [-cdnostvx] [-l] [-r] [-h options] [-I path] [-V version] [-p path] file...

A *web* (``.w`` file) mixes LaTeX prose with *scraps* of code.  The tool
*tangles* the web (writes the code files it defines) and *weaves* it (writes a
``.tex`` file in which every scrap is typeset with cross references and
indices).  Written in plain Python 3.11 with the standard library only; the
byte-for-byte behaviour follows the conformance corpus recorded from the real
nuweb 1.60 (``shared/nuweb-conformance``).

How it works, in the order the program runs:

1. **Reading** (`Reader`).  Every source file is decoded, CRLF line ends
   become LF, and the text is split into *tokens*: runs of plain text and
   two-character at-sequences (``@d``, ``@{``, ``@<`` ...).  ``@@`` is a
   literal at sign.  ``@i file`` is resolved right here, so the rest of the
   program sees one stream of tokens that spans all included files (as nuweb's
   own reader does), and so is ``@r x``, which makes ``x`` the escape
   character for the rest of the web.  An at-sequence nuweb does not know, and
   a lone escape character at the very end, are fatal: ``bad @ sequence``,
   with file and line, exit 255, before anything is written.

2. **Scraps** (`Parser`).  One pass over the tokens builds the document: runs
   of text, scraps (``@o``/``@O`` files, ``@d``/``@D`` fragments, ``@q``
   quoted fragments), index commands (``@f @m @u``), block comments ``@c``,
   labels ``@x``, and uses and scraps in the running text (these only get
   typeset: no number, no cross reference).  A scrap body becomes a list of
   *parts*: strings of code and tuples for the at-sequences inside it (a
   fragment use with its arguments, old-style ``@(a@,b@)`` ones included, a
   parameter ``@1``..``@9``, ``@f`` ``@t`` ``@v``, ``@#``, ``@%``, ``@_``,
   ``@c``, ``@x``).  Every scrap, and every scrap written as an argument
   inside a use, takes the next scrap number when it is read.  ``@{ @}``
   pairs inside a scrap are literal braces when tangling, but the weave ends
   the scrap at the first closer and sets the rest as text, as nuweb's two
   passes do.  The identifier lists ``@| @+ @- @*`` that end a scrap declare
   definitions and uses (`Web.declare`).  ``@s`` starts a new local
   *sector*, ``@S`` returns to the base one: fragment names and identifiers
   of different sectors never meet, except through ``@d+``, ``@<+...@>``,
   ``@+`` and ``@-``, which refer to the global sector.

3. **Name resolution** (`Web.lookup`).  A fragment name is normalised
   (whitespace runs become one blank; each parameter ``@'x@'`` becomes a
   placeholder ``\\001``).  A name that ends in ``...`` is an *abbreviation*:
   it resolves to the earliest-known name it is a prefix of (with a warning
   when there are several), or, when none is known yet, it is kept as a
   prefix that later, longer spellings extend.  Names are resolved while
   reading, so every use and definition points at one `Name` object; the
   weave checks each abbreviation once more against all names, and warns
   again where it has become ambiguous, as nuweb's second pass does.

4. **Expansion with indentation** (`Tangler`).  Each output file is written
   by expanding its scraps.  A use ``@<name@>`` is expanded at the column where
   it stands: every line of the fragment after its first is preceded by the
   indentation of the use (spaces, or with ``@o file -t`` the tabs and spaces
   of the text before the use).  The indentation after a newline is written
   lazily: it is not written for an empty line, it is written before the next
   character, and it is written when a scrap ends (so a fragment ending with a
   newline used on a line of its own leaves an indentation-only line, exactly
   like nuweb).  ``@#`` at the start of a line suppresses it.  Tabs are
   expanded to multiples of eight relative to the fragment's own margin.
   Parameters are bound to the use's arguments (literal text, fragment uses
   or embedded scraps, each evaluated in the caller's parameter context) or
   default to their names.  ``-d`` adds ``#line`` directives, ``-cc -c+ -cp``
   comments naming each fragment; ``@c`` writes the last block comment in
   the file's comment style.  A fragment that uses itself is fatal.  The
   expansion does not recurse in Python (see `Tangler.run`), so fragments
   nest as deeply as memory allows.
   Output goes to a temporary file next to the target; the target is replaced
   only when the bytes differ (``-c``: always), so unchanged files keep their
   modification time; missing folders are created.

5. **Cross references** (`Weaver`).  Each scrap gets ``\\label{scrapN}``.
   Scrap references are page numbers read from the ``.aux`` file LaTeX wrote
   on the previous run (``\\newlabel{scrapN}{{..}{page}..}``, plain or
   hyperref form); several scraps on one page get letters ``1a 1b`` (scraps
   without a label there, such as arguments, are passed over).  With
   ``-n`` they are scrap numbers.  Unknown numbers print ``?`` and a warning
   to rerun.  Under each scrap: where a fragment is defined and used, which
   files consist of several scraps, and which identifiers it defines and uses.

6. **Indices**.  Identifier uses are found by splitting every scrap's code
   (and literal arguments) into runs of word characters and runs of operator
   characters: a declared identifier is used where it equals a whole run, so
   ``count`` does not match ``counter`` and ``<=>`` does not match ``<=>=``.
   A scrap that defines an identifier counts as a use too, so each of
   several defining scraps lists the others.  ``@f`` lists files, ``@m``
   fragments, ``@u`` identifiers (``@m+ @u+`` the global ones), sorted
   without regard to case and passing over ``|`` (`robs_compare`).

Options (as nuweb 1.60): ``-t`` no .tex file; ``-o`` no output files; ``-c``
replace output files even when unchanged; ``-n`` number scraps 1, 2, 3 instead
of page numbers; ``-s`` no "File defined by" lists; ``-x`` scrap labels in
``-cc/-c+/-cp`` comments and ``@t``; ``-l`` typeset scraps with ``\\lstinline``;
``-r`` hyperlinks (``\\hypertarget``/``\\hyperlink``); ``-h opts`` hyperlinks,
and ``\\NWuseHyperlinks`` expands to ``\\usepackage[opts]{hyperref}``; ``-d``
also lists used but never defined ("dangling") fragments in the ``@m`` index;
``-v`` progress messages; ``-I dir`` include search path; ``-V text`` the
text of ``@v``; ``-p dir`` where the .tex and output files are written (the
.aux is read from there too).  Messages go to stderr prefixed ``nuweb:``; the
exit status is 0, or 255 after a fatal error.

Deliberate departures from nuweb 1.60 (see the corpus README): missing output
folders are created and no temporary file is left behind; lines have no
length limit; non-ASCII fragment names work in uses too; CRLF input is read
as line ends; an identifier use is found wherever it stands (nuweb misses one
that begins exactly at its 1,024-byte block boundary).  Where the corpus
records nuweb's behaviour it is followed, even the partial temporary file
``nw000000`` that a recursive fragment leaves.
"""

import bisect
import functools
import os
import re
import sys

PLACEHOLDER = '\001'          # stands for a parameter inside a fragment name
SPACES = ' \t\n\r\f\v'        # C's isspace()

# The characters that may follow an at sign (anything else is fatal).
AT_CODES = set('dDoOqQ{}[]()<>|\'%#_fmuvti123456789@xsScr+-*,')

MAX_INCLUDE_DEPTH = 10        # nuweb's limit on nested @i (it also ends an include loop)

USAGE_FLAGS = ('unexpected argument ignored.  Usage is: nuweb [-cdnostvx] '
               '[-I path] [-V version] [-h options] [-p path] file...')
USAGE_FILE = ('expected a file name.  Usage is: nuweb [-cnotv] [-p path] '
              'file-name...')


class Fatal(Exception):
    """An error after which nuweb stops with exit status 255."""


def warn(message):
    warn_plain('nuweb: ' + message)


def warn_plain(message):
    """A message on stderr; undecodable bytes of the input are written back as they were."""
    sys.stderr.flush()
    sys.stderr.buffer.write((message + '\n').encode('utf-8', 'surrogateescape'))
    sys.stderr.buffer.flush()


def _upper(c):
    return chr(ord(c) - 32) if 'a' <= c <= 'z' else c


def robs_compare(x, y):
    """nuweb's order of names: without regard to case (upper case first on a tie), and
    a '|' (invisible when typeset) is skipped."""
    tie = 0
    i = j = 0
    while i < len(x) and j < len(y):
        if x[i] == '|':
            i += 1
        if y[j] == '|':
            j += 1
        if i == len(x) or j == len(y):
            break
        a, b = x[i], y[j]
        i += 1
        j += 1
        if a == b:
            continue
        if _upper(a) == _upper(b):
            tie = tie or (1 if 'a' <= a <= 'z' else -1)
            continue
        return 2 * (ord(_upper(a)) - ord(_upper(b)))
    if i < len(x):
        return 2
    if j < len(y):
        return -2
    return tie


sort_key = functools.cmp_to_key(robs_compare)


# ---------------------------------------------------------------------------
# 1. Reading: files -> tokens
# ---------------------------------------------------------------------------

class Token:
    """A run of text (kind 'T') or an at-sequence (kind = the character after @; its text
    is the escape character, or for @r the new one)."""
    __slots__ = ('kind', 'text', 'file', 'line')

    def __init__(self, kind, text, file, line):
        self.kind, self.text, self.file, self.line = kind, text, file, line

    def __repr__(self):
        return 'Token(%r, %r, %s:%d)' % (self.kind, self.text, self.file, self.line)


def read_text(path):
    """Read a source file; CRLF line ends become LF."""
    with open(path, 'rb') as f:
        data = f.read()
    text = data.decode('utf-8', 'surrogateescape')
    if '\r' in text:
        text = text.replace('\r\n', '\n')
    return text


class Reader:
    """Turns the main file and its ``@i`` includes into one token list."""

    def __init__(self, include_dirs):
        self.include_dirs = include_dirs
        self.tokens = []
        self.open_files = []          # the chain of files being read (at most 11, as in nuweb)
        self.escape = '@'             # the escape character (@r changes it)

    def find_include(self, name, including):
        candidates = [name] + [os.path.join(d, name) for d in self.include_dirs]
        candidates.append(os.path.join(os.path.dirname(including), name))
        for path in candidates:
            if os.path.isfile(path):
                return path
        return None

    def read(self, path, shown_name):
        """Append the tokens of one file (and of the files it includes)."""
        self.open_files.append(path)
        text = read_text(path)
        out = self.tokens
        line = 1
        pos = 0
        while True:
            esc = self.escape
            at = text.find(esc, pos)
            plain = text[pos:] if at < 0 else text[pos:at]
            if plain:
                out.append(Token('T', plain, shown_name, line))
                line += plain.count('\n')
            if at < 0:
                break
            if at + 1 == len(text):
                # a lone escape character at the end: nuweb reads EOF (-1) as the code
                raise Fatal('bad @ sequence \udcff[-1] (%s, line %d)' % (shown_name, line))
            code = text[at + 1]
            pos = at + 2
            if code == esc:
                out.append(Token('@', esc, shown_name, line))
            elif code == 'i':
                pos, line = self.include(text, pos, line, path, shown_name)
            elif code == 'r':
                # @r x: x is the escape character from here on
                self.escape = text[pos:pos + 1] or esc
                out.append(Token('r', self.escape, shown_name, line))
                pos += 1
            elif code in AT_CODES:
                out.append(Token(code, esc, shown_name, line))
            else:
                raise Fatal('bad @ sequence %s[%d] (%s, line %d)' % (code, ord(code), shown_name, line))
        self.open_files.pop()
        return out

    def include(self, text, pos, line, path, shown_name):
        """@i file: the rest of the line names the file; returns the position and line after it."""
        nl = text.find('\n', pos)
        end = len(text) if nl < 0 else nl
        name = text[pos:end].strip(SPACES)
        if len(self.open_files) > MAX_INCLUDE_DEPTH:
            raise Fatal('include nesting too deep (%s, %d)' % (shown_name, line))
        found = self.find_include(name, path)
        if found is None:
            warn("can't open include file %s" % name)
            self.tokens.append(Token('!', "can't open include file %s" % name, shown_name, line))
        else:
            self.read(found, name)
        return (end if nl < 0 else nl + 1), line + (nl >= 0)


# ---------------------------------------------------------------------------
# 2./3. Scraps and names
# ---------------------------------------------------------------------------

BASE_SECTOR = 1               # where fragments and identifiers go outside @s ... @S
GLOBAL_SECTOR = 0             # @d+, @<+...@>, @+, @m+, @u+


class Name:
    """A fragment name (or output file name) with its definitions and uses."""
    __slots__ = ('key', 'prefix_only', 'params', 'defs', 'uses', 'order', 'quoted', 'flags',
                 'sector')

    def __init__(self, key, order, sector=BASE_SECTOR):
        self.key = key                # normalised spelling, \001 for parameters
        self.prefix_only = False      # only known through an abbreviation so far
        self.params = []              # parameter names from the (first) definition
        self.defs = []                # scraps, in document order
        self.uses = []                # numbers of scraps that use it (sorted, unique)
        self.order = order            # when it became known (abbreviations pick the earliest)
        self.quoted = False           # defined with @q: written without expansion
        self.flags = set()            # for output files: flags of their @o lines (d i t cc c+ cp)
        self.sector = sector          # fragments of different sectors never meet


class Scrap:
    """One scrap: ``@o``/``@d``/``@q`` bodies, and scraps given as use arguments."""
    __slots__ = ('num', 'kind', 'name', 'parts', 'file', 'line', 'style', 'big', 'sector',
                 'escape', 'def_idents', 'use_idents', 'code_text', 'woven_parts', 'woven_tail')

    def __init__(self, num, kind, file, line, sector=BASE_SECTOR, escape='@'):
        self.num = num                # None for a scrap in the running text
        self.kind = kind              # 'o' file, 'd' fragment, 'q' quoted, 'a' argument, 'i' in text
        self.name = None
        self.parts = []
        self.file = file
        self.line = line              # line of the first code character
        self.style = '{'              # '{' verbatim, '[' paragraph, '(' math
        self.big = False              # @O / @D
        self.sector = sector
        self.escape = escape          # the escape character when the scrap was read
        self.def_idents = []          # identifiers it defines (sorted, one per spelling)
        self.use_idents = []          # identifiers it uses (sorted, one per spelling)
        self.code_text = []           # code and literal arguments, searched for identifier uses
        self.woven_parts = None       # parts up to a nested closer: the weave ends the scrap there
        self.woven_tail = None        # and weaves the rest as running text


class Use:
    """A fragment use ``@<name@>`` with its arguments."""
    __slots__ = ('name', 'args', 'old_args', 'file', 'line', 'abbreviated')

    def __init__(self, name, args, file, line):
        self.name, self.args, self.file, self.line = name, args, file, line
        self.old_args = []            # scraps of the old form @<name@(a@,b@)@>
        self.abbreviated = None       # the prefix, for a use written with "..."


class Ident:
    """A user identifier (declared after @|, @+, @-, @*) of one sector."""
    __slots__ = ('word', 'sector', 'defs', 'uses')

    def __init__(self, word, sector):
        self.word, self.sector = word, sector
        self.defs = []                # scrap numbers, in the order nuweb learns them
        self.uses = []


def add_once(nums, num):
    """Append a scrap number unless it is the last one already (as nuweb's lists do)."""
    if not nums or nums[-1] != num:
        nums.append(num)


def add_sorted(idents, ident):
    """Insert into a scrap's identifier list, sorted, one entry per spelling."""
    keys = [sort_key(i.word) for i in idents]
    k = bisect.bisect_left(keys, sort_key(ident.word))
    if k == len(idents) or robs_compare(idents[k].word, ident.word) != 0:
        idents.insert(k, ident)


def normalise(text):
    return ' '.join(text.split())


class Namespace:
    """The fragment names of one sector, with nuweb's abbreviation rules."""

    def __init__(self, web, sector):
        self.web = web
        self.sector = sector
        self.names = {}               # key -> Name
        self.prefixes = []            # names known only as abbreviations
        self.sorted_keys = []         # all keys, sorted: names with a prefix are adjacent

    def _new_name(self, key):
        name = Name(key, len(self.web.name_list), self.sector)
        self.names[key] = name
        self.web.name_list.append(name)
        bisect.insort(self.sorted_keys, key)
        return name

    def _extend(self, name, key):
        """A longer spelling of an abbreviated name becomes its key."""
        if len(key) > len(name.key):
            del self.names[name.key]
            del self.sorted_keys[bisect.bisect_left(self.sorted_keys, name.key)]
            name.key = key
            self.names[key] = name
            bisect.insort(self.sorted_keys, key)

    def with_prefix(self, prefix):
        """Names whose key starts with prefix, or abbreviations that prefix extends."""
        keys = self.sorted_keys
        found = []
        k = bisect.bisect_left(keys, prefix)
        while k < len(keys) and keys[k].startswith(prefix):
            found.append(self.names[keys[k]])
            k += 1
        for name in self.prefixes:
            if prefix.startswith(name.key) and name not in found:
                found.append(name)
        found.sort(key=lambda n: n.order)
        return found

    def lookup(self, key, file, line):
        """Resolve a normalised fragment name (maybe an abbreviation) to a Name."""
        if key.endswith('...'):
            prefix = key[:-3]
            found = self.with_prefix(prefix)
            if not found:
                name = self._new_name(prefix)
                name.prefix_only = True
                self.prefixes.append(name)
                return name
            if len(found) > 1:
                warn_ambiguous(prefix, file, line)
            name = found[0]
            if name.prefix_only:
                self._extend(name, prefix)
            return name
        name = self.names.get(key)
        if name is None:
            name = next((n for n in self.prefixes if key.startswith(n.key)), None)
            if name is None:
                return self._new_name(key)
            self._extend(name, key)
        if name.prefix_only:
            # the full spelling is known now: the abbreviation is complete
            name.prefix_only = False
            self.prefixes.remove(name)
        return name


def warn_ambiguous(prefix, file, line):
    warn('ambiguous prefix @<%s ...@> (%s, line %d)' % (prefix.rstrip(), file, line))


class Web:
    """Everything pass 1 learns: scraps, fragment and file names, identifiers, the document."""

    def __init__(self):
        self.scraps = [None]          # index = scrap number
        self.spaces = {}              # sector -> Namespace
        self.name_list = []           # fragment names of all sectors, in order of first appearance
        self.files = {}               # file name -> Name
        self.doc = []                 # the document, for weaving
        self.idents = {}              # (identifier, sector) -> Ident
        self.labels = {}              # @x label -> (scrap number, sequence in the scrap)

    def new_scrap(self, kind, file, line, sector, escape):
        scrap = Scrap(len(self.scraps), kind, file, line, sector, escape)
        self.scraps.append(scrap)
        return scrap

    def space(self, sector):
        if sector not in self.spaces:
            self.spaces[sector] = Namespace(self, sector)
        return self.spaces[sector]

    def lookup(self, key, file, line, sector=BASE_SECTOR):
        return self.space(sector).lookup(key, file, line)

    def ident(self, word, sector):
        ident = self.idents.get((word, sector))
        if ident is None:
            ident = self.idents[(word, sector)] = Ident(word, sector)
        return ident

    def declare(self, kind, word, scrap):
        """An identifier after @| (defined here), @+ (defined, exported), @* (used here)
        or @- (the exported one used, and defined for this sector)."""
        if kind in '*-':
            ident = self.ident(word, scrap.sector if kind == '*' else GLOBAL_SECTOR)
            add_once(ident.uses, scrap.num)
            add_sorted(scrap.use_idents, ident)
        if kind in '|-+':
            ident = self.ident(word, GLOBAL_SECTOR if kind == '+' else scrap.sector)
            add_once(ident.defs, scrap.num)
            add_sorted(scrap.def_idents, ident)


OPENERS, CLOSERS = '{[(', '}])'

# at-sequences that stand for themselves in a scrap: @# (no indentation on this line),
# @_ (bold), @f (the file name), @t (the fragment's title), @v (the version), @s (no
# indentation for the next use)
SIMPLE_PARTS = {'#': ('hash',), '_': ('us',), 'f': ('f',), 't': ('t',), 'v': ('v',), 's': ('s',)}


class Parser:
    """Pass 1: walks the token list and fills a Web."""

    def __init__(self, tokens, web):
        self.tokens = tokens
        self.pos = 0
        self.web = web
        self.sector = BASE_SECTOR
        self.last_sector = BASE_SECTOR
        self.escape = '@'
        self.block_comment = ''       # the text of the last @c block comment
        self.comment_ends = set()     # positions of the @c tokens that end block comments
        self.closed_by = None         # the at-sequence that ended the last scrap body

    def peek(self):
        return self.tokens[self.pos] if self.pos < len(self.tokens) else None

    def next(self):
        tok = self.tokens[self.pos] if self.pos < len(self.tokens) else None
        self.pos += 1
        return tok

    def text_until(self, closer):
        """The text up to the at-sequence `closer` (e.g. the @' or @} that ends it); any other
        at-sequence inside counts as a literal escape character."""
        text = []
        while True:
            t = self.next()
            if t is None or t.kind == closer:
                return ''.join(text)
            text.append(t.text)

    def plus_sign(self):
        """A '+' right after @d, @<, @m or @u: the global sector."""
        tok = self.peek()
        if tok is not None and tok.kind == 'T' and tok.text.startswith('+'):
            rest = tok.text[1:]
            if rest:
                self.tokens[self.pos] = Token('T', rest, tok.file, tok.line)
            else:
                self.pos += 1
            return True
        return False

    # -- the document level ---------------------------------------------------

    def parse(self):
        doc = self.web.doc
        skip_space = False
        while True:
            tok = self.next()
            if tok is None:
                break
            kind = tok.kind
            if kind == 'T':
                text = tok.text
                if skip_space:
                    text = text.lstrip(SPACES)
                    if not text:
                        continue
                    skip_space = False
                doc.append(('text', text))
                continue
            skip_space = False
            if kind in 'oOdDqQ':
                scrap = self.definition(tok)
                doc.append(('scrap', scrap))
                if scrap.woven_tail is None:
                    skip_space = True
                else:
                    doc.append(('text', scrap.woven_tail.lstrip(SPACES)))
            else:
                self.document_command(tok, doc)

    def definition(self, tok):
        kind = tok.kind
        if kind in 'oO':
            return self.file_definition(tok, kind == 'O')
        return self.fragment_definition(tok, kind in 'DQ', kind in 'qQ')

    def document_command(self, tok, doc):
        """An at-sequence in the running text (other than a definition)."""
        kind = tok.kind
        if kind == '@':
            doc.append(('text', tok.text))
        elif kind in 'fmu':
            sector = GLOBAL_SECTOR if kind != 'f' and self.plus_sign() else self.sector
            doc.append(('index', kind, sector))
        elif kind == '<':
            doc.append(('textuse', self.use(tok, None)))
        elif kind in OPENERS:
            doc.append(('inline', self.text_scrap(tok)))
        elif kind == 'v':
            doc.append(('version',))
        elif kind == 'x':
            doc.append(('label', self.text_until('x')))
        elif kind == 'c':
            doc.append(('block',))
            if self.pos - 1 not in self.comment_ends:
                self.block_comment = self.collect_block_comment()
        elif kind == 'r':
            self.escape = tok.text
            doc.append(('escape', tok.text))
            self.drop_next_character()
        elif kind == 's':
            self.last_sector += 1
            self.sector = self.last_sector
        elif kind == 'S':
            self.sector = BASE_SECTOR
        elif kind == '!':
            doc.append(('warn', tok.text))
        else:
            warn('unexpected %s sequence ignored (%s, line %d)' % (tok.text, tok.file, tok.line))

    def collect_block_comment(self):
        """The text of a block comment: the running text after @c up to the next @c (which
        pass 1 takes as its end, though the weave sees it) or definition.  Blanks and
        single line ends become one blank; an empty line becomes a line end."""
        raw = []
        k = self.pos
        while k < len(self.tokens):
            tok = self.tokens[k]
            if tok.kind in 'dDqQoO':
                break
            if tok.kind == 'c':
                self.comment_ends.add(k)
                break
            raw.append(tok.text if tok.kind == 'T' else tok.text + tok.kind)
            k += 1
        text = re.sub(r' +', ' ', ''.join(raw).lstrip(' \t\n'))
        return re.sub(r'\n\n+|\n', lambda m: '\n' if len(m.group()) > 1 else ' ', text)

    def drop_next_character(self):
        """The weave reads the new escape character after @r once more, as the start of
        an at-sequence: the character after it is lost."""
        tok = self.peek()
        if tok is not None and tok.kind == 'T':
            self.tokens[self.pos] = Token('T', tok.text[1:], tok.file, tok.line)

    def header_text(self, start, missing, strict):
        """Text of a definition header, up to the token that opens the scrap; missing:
        nuweb's message when no scrap follows; strict: other at-sequences are fatal (in a
        fragment name), else ignored (in a file's line, as nuweb does)."""
        parts = []
        while True:
            tok = self.peek()
            if tok is None:
                raise Fatal('%s (%s, %d)' % (missing, start.file, start.line))
            if tok.kind in OPENERS:
                return parts
            self.pos += 1
            if tok.kind in 'T@':
                parts.append(tok.text)
            elif tok.kind == "'":
                parts.append((self.text_until("'"),))
            elif strict:
                raise Fatal('unexpected %s%s in fragment definition name (%s, %d)'
                            % (tok.text, tok.kind, start.file, start.line))

    def file_definition(self, tok, big):
        missing = 'expected %s{, %s[, or %s( after file name' % ((self.escape,) * 3)
        header = ''.join(p for p in self.header_text(tok, missing, False) if isinstance(p, str))
        words = header.split()
        if not words:
            raise Fatal('expected file name (%s, %d)' % (tok.file, tok.line))
        fname = words[0]
        name = self.web.files.get(fname)
        if name is None:
            name = Name(fname, len(self.web.files))
            self.web.files[fname] = name
        for word in words[1:]:
            # -d -i -t, and the comment styles -cc -c+ -cp; letters may be combined: -dt
            letters = word[1:] if word.startswith('-') else ''
            j = 0
            while j < len(letters):
                if letters[j] == 'c':
                    name.flags.add(letters[j:j + 2])
                    j += 2
                else:
                    name.flags.add(letters[j])
                    j += 1
        return self.scrap_body('o', name, big)

    def fragment_definition(self, tok, big, quoted):
        sector = GLOBAL_SECTOR if self.plus_sign() else self.sector
        parts = self.header_text(tok, 'expected fragment name', True)
        key_parts, params = [], []
        for p in parts:
            if isinstance(p, tuple):
                key_parts.append(PLACEHOLDER)
                params.append(p[0])
            else:
                key_parts.append(p)
        key = normalise(''.join(key_parts))
        if not key:
            opener = self.peek()
            raise Fatal('empty name (%s, %d)' % (opener.file, opener.line))
        name = self.web.lookup(key, tok.file, tok.line, sector)
        if params and not name.params:
            name.params = params
        if quoted:
            name.quoted = True
        return self.scrap_body('q' if quoted else 'd', name, big)

    def scrap_body(self, kind, name, big):
        opener = self.next()
        scrap = self.web.new_scrap(kind, opener.file, opener.line, self.sector, self.escape)
        scrap.name = name
        scrap.big = big
        scrap.style = opener.kind
        scrap.parts = self.parts(scrap)
        name.defs.append(scrap)
        return scrap

    def text_scrap(self, opener):
        """A scrap in the running text: typeset only; it takes no number and uses nothing."""
        scrap = Scrap(None, 'i', opener.file, opener.line, self.sector, self.escape)
        scrap.style = opener.kind
        scrap.parts = self.parts(scrap)
        return scrap

    # -- inside a scrap -------------------------------------------------------

    def new_argument_scrap(self, tok, text_level):
        if text_level:
            return Scrap(None, 'i', tok.file, tok.line, self.sector, self.escape)
        return self.web.new_scrap('a', tok.file, tok.line, self.sector, self.escape)

    def parts(self, scrap, closers=CLOSERS):
        """Parse a scrap body up to its closing at-sequence; returns the parts.

        Nested @{ @} (and @[ @], @( @)) pairs are literal braces when tangling; the weave
        ends the scrap at the first closer (as nuweb's two passes do)."""
        parts = []
        code = scrap.code_text
        depth = 1
        openers = set()               # where nested openers stand (the weave drops them)
        labels = 0
        while True:
            tok = self.next()
            if tok is None:
                raise self.end_of_file_in(scrap)
            kind = tok.kind
            if kind in 'T@' and scrap.woven_tail is not None:
                scrap.woven_tail.append(tok.text)
            if kind in 'T@':
                parts.append(tok.text)
                code.append(tok.text)
            elif kind in OPENERS:
                depth += 1
                openers.add(len(parts))
                parts.append(kind)
            elif kind in CLOSERS and depth > 1:
                depth -= 1
                if scrap.woven_parts is None:
                    scrap.woven_parts = [p for k, p in enumerate(parts) if k not in openers]
                    scrap.woven_tail = []
                parts.append(kind)
            elif kind in closers:
                self.closed_by = kind
                break
            elif kind in '|+-*':
                self.identifiers(scrap, kind)
                break
            elif kind == '<':
                use = self.use(tok, scrap)
                parts.append(('use', use))
                # literal and scrap arguments are code of this scrap; the name is not
                argument_code(use, code)
            elif kind in '123456789':
                parts.append(('param', int(kind)))
                code.append('\n')
            elif kind == '%':
                self.skip_comment()
                parts.append(('nlc',))
            elif kind == 'x':
                labels += 1
                parts.append(('label', self.label(scrap, labels)))
            elif kind == 'c':
                parts.append(('comment', self.block_comment))
            elif kind in SIMPLE_PARTS:
                parts.append(SIMPLE_PARTS[kind])
            elif scrap.kind == 'i' and kind in "'>":
                pass                  # pass 1 skips them in the running text, the weave drops them
            elif kind not in ',!':
                where = 'text at' if scrap.kind == 'i' else 'scrap'
                raise Fatal('unexpected %s%s in %s (%s, %d)' % (tok.text, kind, where, tok.file, tok.line))
            # a stray @, and a missing @i file, are dropped
        if scrap.woven_tail is not None:
            scrap.woven_tail = ''.join(scrap.woven_tail)
        elif openers:
            scrap.woven_parts = [p for k, p in enumerate(parts) if k not in openers]
        return parts

    def end_of_file(self):
        """The file and line where the web ends."""
        last = self.tokens[-1]
        return last.file, last.line + last.text.count('\n')

    def end_of_file_in(self, scrap):
        """nuweb's message for a scrap that never ends (one in the running text names
        where the file ends)."""
        if scrap.kind == 'i':
            return Fatal('unexpected EOF in text at (%s, %d)' % self.end_of_file())
        return Fatal('unexpect EOF in (%s, %d)' % (scrap.file, scrap.line))

    def label(self, scrap, seq):
        """@x name @x: a place in a scrap that text can refer to."""
        name = self.text_until('x')
        if scrap.num is None:
            return name
        if not name:
            warn_plain('Empty label.')
        elif name in self.web.labels:
            warn_plain('Duplicate label %s.' % name)
        else:
            self.web.labels[name] = (scrap.num, seq)
        return name

    def identifiers(self, scrap, kind):
        """The identifier lists that end a scrap: @| a b, and @+ @- @* lists after it."""
        while True:
            words = []
            while True:
                t = self.next()
                if t is None:
                    raise self.end_of_file_in(scrap)
                if t.kind not in 'T@':
                    break
                words.append(t.text)
            if scrap.num is not None:
                for word in ''.join(words).split():
                    self.web.declare(kind, word, scrap)
            if t.kind not in '|+-*':
                self.closed_by = t.kind
                return
            kind = t.kind

    def skip_comment(self):
        """``@%``: drop the rest of the line (the newline itself stays, as ('nlc',))."""
        while True:
            tok = self.peek()
            if tok is None:
                return
            if tok.kind == 'T':
                nl = tok.text.find('\n')
                if nl >= 0:
                    rest = tok.text[nl + 1:]
                    if rest:
                        self.tokens[self.pos] = Token('T', rest, tok.file, tok.line + 1)
                    else:
                        self.pos += 1
                    return
            self.pos += 1

    def use(self, start, scrap):
        """Parse a use ``@<name@>`` (the ``@<`` is consumed); returns a Use.

        scrap is the scrap it stands in, None in the running text."""
        text_level = scrap is None or scrap.num is None
        sector = GLOBAL_SECTOR if self.plus_sign() else self.sector
        key_parts, args, old_args = [], [], []
        while True:
            tok = self.next()
            if tok is None:
                raise Fatal('unexpected end of file (%s, %d)' % self.end_of_file())
            kind = tok.kind
            if kind == '>':
                break
            if kind in 'T@':
                key_parts.append(tok.text)
            elif kind == "'":
                key_parts.append(PLACEHOLDER)
                args.append(('lit', self.text_until("'")))
            elif kind == '<':
                key_parts.append(PLACEHOLDER)
                args.append(('use', self.use(tok, scrap)))
            elif kind in '123456789':
                key_parts.append(PLACEHOLDER)
                args.append(('param', int(kind)))
            elif kind == '{':
                arg = self.new_argument_scrap(tok, text_level)
                arg.parts = self.parts(arg)
                key_parts.append(PLACEHOLDER)
                args.append(('scrap', arg))
            elif kind == '(':
                old_args = self.old_arguments(tok, text_level)
                self.skip_to('>')
                break
            else:
                raise Fatal('unexpected %s%s in fragment invocation name (%s, %d)'
                            % (tok.text, kind, tok.file, tok.line))
        key = normalise(''.join(key_parts))
        if not key:
            raise Fatal('empty name (%s, %d)' % (tok.file, tok.line))
        use = Use(self.web.lookup(key, start.file, start.line, sector), args, start.file, start.line)
        use.old_args = old_args
        if key.endswith('...'):
            use.abbreviated = (key[:-3], sector)
        return use

    def old_arguments(self, tok, text_level):
        """The old argument form @<name@(a@,b@)@>: each argument is a scrap."""
        scraps = []
        while True:
            arg = self.new_argument_scrap(tok, text_level)
            arg.parts = self.parts(arg, CLOSERS + ',')
            scraps.append(arg)
            if self.closed_by != ',':
                return scraps

    def skip_to(self, kind):
        while True:
            tok = self.next()
            if tok is None or tok.kind == kind:
                return


def argument_code(use, code):
    """Append the code in a use's arguments (for the identifier search)."""
    code.append('\n')
    for arg in use.args:
        if arg[0] == 'lit':
            code.append(arg[1])
        elif arg[0] == 'scrap':
            code.extend(arg[1].code_text)
        elif arg[0] == 'use':
            argument_code(arg[1], code)
        code.append('\n')


def record_uses(web):
    """Cross references: which scraps use which fragments (nested uses and arguments too)."""
    def visit(parts, num):
        for p in parts:
            if type(p) is tuple and p[0] == 'use':
                visit_use(p[1], num)

    def visit_use(use, num):
        use.name.uses.append(num)
        for arg in use.args:
            if arg[0] == 'use':
                visit_use(arg[1], num)
            elif arg[0] == 'scrap':
                visit(arg[1].parts, num)
        for scrap in use.old_args:
            visit(scrap.parts, num)

    for scrap in web.scraps[1:]:
        if scrap.kind != 'a':
            visit(scrap.parts, scrap.num)
    for name in web.name_list:
        name.uses = sorted(set(name.uses))


_RUNS = re.compile(r'[A-Za-z0-9_]+|[!#%$^&*\-+=/|~<>]+')


def record_identifiers(web):
    """nuweb's search: every scrap whose code holds a declared identifier of its sector
    uses it (a defining scrap too, though its footer does not list it)."""
    by_sector = {}
    for ident in web.idents.values():
        by_sector.setdefault(ident.sector, []).append(ident)
    for scrap in web.scraps[1:]:
        idents = by_sector.get(scrap.sector)
        if scrap.kind == 'a' or not idents:
            continue
        text = ''.join(scrap.code_text)
        runs = set(_RUNS.findall(text))
        for ident in idents:
            word = ident.word
            found = word in runs if _RUNS.fullmatch(word) else find_identifier(text, word)
            if found:
                add_once(ident.uses, scrap.num)
                if scrap.num not in ident.defs:
                    add_sorted(scrap.use_idents, ident)



def _char_class(c):
    if c.isascii() and (c.isalnum() or c == '_'):
        return 1
    if c in '!#%$^&*-+=/|~<>':
        return 2
    return 0


def find_identifier(text, ident):
    """Is a declared identifier that mixes character classes used in text?"""
    first, last = _char_class(ident[0]), _char_class(ident[-1])
    start = text.find(ident)
    while start >= 0:
        end = start + len(ident)
        before = _char_class(text[start - 1]) if start > 0 else 0
        after = _char_class(text[end]) if end < len(text) else 0
        if not (first and before == first) and not (last and after == last):
            return True
        start = text.find(ident, start + 1)
    return False


# ---------------------------------------------------------------------------
# Scrap labels: scrap numbers (-n) or page numbers from the .aux file
# ---------------------------------------------------------------------------

_NEWLABEL = re.compile(r'\\newlabel\{scrap(\d+)\}\{\{[^}]*\}\{(\d+)\}')


class Labels:
    """How scraps are referred to: '3', '12b', or '?' when the page is not known."""

    def __init__(self, web, numbered, aux_path):
        self.count = len(web.scraps)
        self.page = [None] * self.count
        self.letter = [''] * self.count
        if numbered:
            self.page = list(range(self.count))
            return
        try:
            with open(aux_path, encoding='latin-1') as f:
                for line in f:
                    m = _NEWLABEL.match(line)
                    if m:
                        num = int(m.group(1))
                        if num < self.count:
                            self.page[num] = int(m.group(2))
        except OSError:
            pass
        # several scraps on one page: 1a, 1b, ... (scraps without a page are passed over)
        known = [num for num in range(1, self.count) if self.page[num] is not None]
        for i, j in zip(known, known[1:]):
            if self.page[i] == self.page[j]:
                self.letter[i] = self.letter[i] or 'a'
                self.letter[j] = chr(ord(self.letter[i]) + 1)

    def label(self, num):
        page = self.page[num]
        if page is None:
            return '?'
        return '%d%s' % (page, self.letter[num])


# ---------------------------------------------------------------------------
# 4. Tangling: expansion with indentation
# ---------------------------------------------------------------------------

def expand_tabs(segment, col):
    """Expand tabs in one line segment that starts at (local) column col."""
    out = []
    for k, piece in enumerate(segment.split('\t')):
        if k:
            n = 8 - (col % 8)
            out.append(' ' * n)
            col += n
        out.append(piece)
        col += len(piece)
    return ''.join(out)


_NONTAB = re.compile(r'[^\t]')


class Tangler:
    """Writes one output file (or a fragment's text for a text-level use).

    Expansion nests as deep as the web's fragments do, so it does not recurse in
    Python: `fragment`, `parts`, `param` and `use` are generators that yield the
    expansions they need, and `run` drives them from an explicit stack."""

    def __init__(self, tool, flags, file_name):
        self.tool = tool
        self.out = []
        self.delayed = False          # indentation owed after a newline
        self.active = set()           # names being expanded (recursion check)
        self.file_name = file_name
        self.current = (None, None)   # the use being expanded and its caller's env (for @t)
        self.debug = 'd' in flags
        self.indent = 'i' not in flags
        self.keep_tabs = 't' in flags
        self.comment = None
        for style in COMMENT_STYLES:
            if style in flags:
                self.comment = style

    @staticmethod
    def run(task):
        """Drive a generator and every generator it yields, depth first."""
        stack = [task]
        while stack:
            sub = next(stack[-1], None)
            if sub is None:
                stack.pop()
            else:
                stack.append(sub)

    # -- low level --------------------------------------------------------------

    def flush(self, prefix):
        if self.indent and prefix:
            self.out.append(prefix)
        self.delayed = False

    def text(self, s, prefix, line):
        """Write code text; line = [local column, indentation chars of this line, blank so far,
        column of an @s on this line or None]."""
        out = self.out
        segments = s.split('\n')
        for k, seg in enumerate(segments):
            if k:
                out.append('\n')
                self.delayed = True
                line[0] = 0
                line[1] = ''
                line[2] = True
                line[3] = None
            if seg:
                if self.delayed:
                    self.flush(prefix)
                if '\t' in seg and not self.keep_tabs:
                    seg = expand_tabs(seg, line[0])
                out.append(seg)
                line[0] += len(seg)
                if self.keep_tabs:
                    line[1] += _NONTAB.sub(' ', seg)
                if line[2] and seg.strip(' \t'):
                    line[2] = False

    def block_comment(self, text, prefix, line):
        """@c: the last block comment, as a comment in the file's style, broken into
        lines after column 60 and at its paragraph ends."""
        begin, mid, end = COMMENT_STYLES.get(self.comment, ('', '', '', ''))[:3]
        if self.delayed:
            self.flush(prefix)
        margin = ' ' * (len(prefix) + line[0])
        out = [begin]
        column = len(margin) + len(begin)
        k, n = 0, len(text)
        while k < n:
            # a word, and the blank or line end before it
            while True:
                out.append(text[k])
                column += 1
                k += 1
                if k == n or text[k] <= ' ':
                    break
            if k < n and (text[k] == '\n' or (text[k] == ' ' and column > 60)):
                out.append('\n' + margin)
                column = len(margin)
                k += 1
                if k < n:
                    out.append(mid)
                    column += len(mid)
        out.append(end)
        self.out.append(''.join(out))
        line[0] = column + len(end) - len(prefix)
        line[2] = False

    # -- scraps and uses ----------------------------------------------------------

    def fragment(self, scraps, prefix, env):
        """Expand the scraps of one fragment (or file) with the indentation prefix.

        env binds the parameters @1..@9: a list of (argument, the caller's env).
        """
        for scrap in scraps:
            line = new_line()
            if self.debug:
                # the directive ends with the scrap's indentation; indentation
                # still owed by the caller's newline follows it (as in nuweb)
                self.out.append('\n#line %d "%s"\n' % (scrap.line, scrap.file))
                if self.indent:
                    self.out.append(prefix)
            if self.delayed:
                self.flush(prefix)
            if scrap.kind == 'q':
                self.text(quoted_parts(scrap.parts, scrap.escape), prefix, line)
            else:
                yield self.parts(scrap.parts, prefix, env, line)
            if self.delayed:
                self.flush(prefix)

    def parts(self, parts, prefix, env, line):
        tool = self.tool
        for p in parts:
            if type(p) is str:
                self.text(p, prefix, line)
                continue
            kind = p[0]
            if kind == 'use':
                yield self.use(p[1], prefix, env, line)
            elif kind == 'param':
                yield self.param(p[1], prefix, env, line)
            elif kind == 'nlc':
                self.text('\n', prefix, line)
            elif kind == 'hash':
                # @# right after a newline: this line gets no indentation
                self.delayed = False
            elif kind == 'f':
                self.text(self.file_name, prefix, line)
            elif kind == 't':
                use, use_env = self.current
                self.text(tool.title(use, tool.xref, use_env), prefix, line)
            elif kind == 'v':
                self.text(tool.version, prefix, line)
            elif kind == 'label':
                self.text(tool.label_text(p[1]), prefix, line)
            elif kind == 'comment':
                self.block_comment(p[1], prefix, line)
            elif kind == 's':
                line[3] = line[0]
            # 'us' (@_) only changes the typesetting

    def param(self, n, prefix, env, line):
        if env is None or n > len(env):
            return
        arg, arg_env = env[n - 1]
        kind = arg[0]
        if kind == 'lit':
            self.text(arg[1], prefix, line)
        elif kind == 'use':
            yield self.use(arg[1], prefix, arg_env, line)
        elif kind == 'scrap':
            yield self.parts(arg[1].parts, prefix, arg_env, line)

    def child_prefix(self, prefix, line):
        if line[3] is not None:
            # after @s: indented only by what follows the @s
            return ' ' * (line[0] - line[3])
        if self.keep_tabs:
            return prefix + line[1]
        return prefix + ' ' * line[0]

    def use(self, use, prefix, env, line):
        """Expand a use at the current column: its scraps get prefix + this line's indentation."""
        name = use.name
        tool = self.tool
        if not name.defs:
            if not tool.weave:
                # when weaving, the weave reports it ("never defined")
                warn('macro never defined <%s>' % name.key)
            self.text(tool.quoted_use(use), prefix, line)
            return
        if name in self.active:
            raise Fatal('recursive macro discovered involving <%s>' % name.key)
        inner = self.child_prefix(prefix, line)
        if self.comment and line[2] and line[3] is None:
            if self.delayed:
                self.flush(prefix)
            self.out.append(COMMENT_STYLES[self.comment][3] % tool.title(use, tool.xref, env))
            self.out.append('\n')
            self.flush(inner)
        self.active.add(name)
        outer, self.current = self.current, (use, env)
        yield self.fragment(name.defs, inner, bind_arguments(use, env))
        self.current = outer
        self.active.discard(name)
        if self.debug:
            self.out.append('\n#line %d "%s"\n' % (use.line, use.file))
            self.delayed = True

    def result(self):
        return ''.join(self.out)


# -cc -c+ -cp: how a block comment begins, goes on and ends, and the one-line comment
# that names a fragment
COMMENT_STYLES = {'cc': ('/* ', ' * ', ' */', '/* %s */'),
                  'c+': ('// ', '// ', '', '// %s'),
                  'cp': ('# ', '# ', '', '# %s')}


def new_line():
    """The state of a line being written (see `Tangler.text`)."""
    return [0, '', True, None]


def bind_arguments(use, env):
    """The parameters @1..@9 of a use: its arguments (or the old form's), each with the
    env it is evaluated in; missing ones default to the parameter names."""
    bound = []
    if use.args:
        for arg in use.args:
            if arg[0] == 'param':
                n = arg[1]
                bound.append(env[n - 1] if env and n <= len(env) else (('lit', ''), None))
            else:
                bound.append((arg, env))
    else:
        bound = [(('scrap', scrap), env) for scrap in use.old_args]
    for pname in use.name.params[len(bound):]:
        bound.append((('lit', pname), None))
    return bound


def argument_text(parts, env):
    """An embedded scrap argument in a title: its text, parameters given by env."""
    out = []
    for p in parts:
        if type(p) is str:
            out.append(p)
        elif p[0] == 'param' and env and p[1] <= len(env) and env[p[1] - 1][0][0] == 'lit':
            out.append(env[p[1] - 1][0][1])
    return ''.join(out)


def quoted_parts(parts, esc):
    """A quoted (@q) scrap as nuweb source: uses are written, not expanded."""
    out = []
    for p in parts:
        if type(p) is str:
            out.append(p.replace(esc, esc + esc))
        elif p[0] == 'use':
            out.append(quoted_use_source(p[1], esc))
        elif p[0] == 'param':
            out.append('%s%d' % (esc, p[1]))
        elif p[0] == 'nlc':
            out.append('\n')
        elif p[0] == 'label':
            out.append('%sx%s%sx' % (esc, p[1], esc))
        else:
            out.append(esc + {'hash': '#', 'us': '_', 'comment': 'c'}.get(p[0], p[0]))
    return ''.join(out)


def quoted_use_source(use, esc):
    """A use as nuweb source, with its full name: @<name @'arg@'@>."""
    args = use.args
    params = use.name.params
    pieces = use.name.key.split(PLACEHOLDER)
    out = [esc + '<', pieces[0]]
    for k, piece in enumerate(pieces[1:]):
        arg = args[k] if k < len(args) else ('lit', params[k] if k < len(params) else '')
        if arg[0] == 'lit':
            out.append("%s'%s%s'" % (esc, arg[1], esc))
        elif arg[0] == 'use':
            out.append(quoted_use_source(arg[1], esc))
        elif arg[0] == 'param':
            out.append('%s%d' % (esc, arg[1]))
        else:
            out.append('%s{%s%s}' % (esc, quoted_parts(arg[1].parts, esc), esc))
        out.append(piece)
    out.append(esc + '>')
    return ''.join(out)


# ---------------------------------------------------------------------------
# 5./6. Weaving: LaTeX with cross references and indices
# ---------------------------------------------------------------------------

PREAMBLE = r'''\newcommand{\NWtarget}[2]{%s}
\newcommand{\NWlink}[2]{%s}
\newcommand{\NWtxtMacroDefBy}{Fragment defined by}
\newcommand{\NWtxtMacroRefIn}{Fragment referenced in}
\newcommand{\NWtxtMacroNoRef}{Fragment never referenced}
\newcommand{\NWtxtDefBy}{Defined by}
\newcommand{\NWtxtRefIn}{Referenced in}
\newcommand{\NWtxtNoRef}{Not referenced}
\newcommand{\NWtxtFileDefBy}{File defined by}
\newcommand{\NWtxtIdentsUsed}{Uses:}
\newcommand{\NWtxtIdentsNotUsed}{Never used}
\newcommand{\NWtxtIdentsDefed}{Defines:}
\newcommand{\NWsep}{${\diamond}$}
\newcommand{\NWnotglobal}{(not defined globally)}
\newcommand{\NWuseHyperlinks}{%s}
'''

LIST_START = (r'\begin{list}{}{\setlength{\itemsep}{-\parsep}'
              r'\setlength{\itemindent}{-\leftmargin}}')


class Weaver:
    """Writes the .tex file: the document text, the scraps and the indices."""

    def __init__(self, tool):
        self.tool = tool
        self.web = tool.web
        self.labels = tool.labels()
        self.verb = '\\lstinline' if tool.listings else '\\verb'
        self.esc = '@'                # the escape character: it also delimits \verb
        self.in_block = False         # inside the minipage a block comment opened
        self.warned_rerun = False
        self.current_params = ()      # parameter names of the fragment being woven

    # -- references -------------------------------------------------------------

    def label(self, num):
        lab = self.labels.label(num)
        if lab == '?' and not self.warned_rerun:
            self.warned_rerun = True
            warn("you'll need to rerun nuweb after running latex")
        return lab

    def refs(self, nums):
        return self.marked_refs([(num, False) for num in nums])

    def marked_refs(self, items):
        """A list of scrap references: \\NWlink{nuweb1a}{1a}\\NWlink{nuweb1b}{b}\\NWlink{nuweb3}{, 3}.

        items are (scrap number, underlined).  A reference on the same page as the one
        before it shows only its letter; underlined ones (definitions, in the identifier
        index) always show their page.
        """
        out = []
        prev = None
        page = self.labels.page
        for k, (num, underlined) in enumerate(items):
            lab = self.label(num)
            if underlined:
                out.append('%s\\underline{\\NWlink{nuweb%s}{%s}}' % (', ' if k else '', lab, lab))
                prev = None
                continue
            pg = page[num]
            if k == 0:
                txt = lab
            elif pg is not None and pg == prev:
                txt = self.labels.letter[num]
            else:
                txt = ', ' + lab
            out.append('\\NWlink{nuweb%s}{%s}' % (lab, txt))
            prev = pg
        return ''.join(out)

    def list_end(self, nums):
        """How nuweb ends a list of references: a longer list with a line end."""
        return '.\n' if len(nums) > 1 else '.'

    def use_refs(self, name):
        if not name.defs:
            warn('never defined <%s>' % name.key)
            return '?'
        first = name.defs[0].num
        lab = self.label(first)
        text = '\\NWlink{nuweb%s}{%s}' % (lab, lab)
        if len(name.defs) > 1:
            text += ', \\ldots\\ '
        return text

    # -- names ----------------------------------------------------------------------

    def name_tex(self, key, fill):
        """A fragment name, its placeholders replaced by fill(k)."""
        pieces = key.split(PLACEHOLDER)
        out = [pieces[0]]
        for k, piece in enumerate(pieces[1:]):
            out.append(fill(k))
            out.append(piece)
        return ''.join(out)

    def def_name(self, name):
        params = name.params
        return self.name_tex(name.key, lambda k: param_box(params[k] if k < len(params) else ''))

    def verbatim(self, text, style):
        """Text set like code: \\verb@text@, the escape character inside it set apart."""
        begin, end, escaped = self.delimiters(style)[:3]
        return begin + text.replace(self.esc, escaped) + end

    def use_name(self, use, style):
        args = use.args
        params = use.name.params

        def fill(k):
            if k >= len(args):
                # an abbreviated use without this argument: the parameter's name
                return self.verbatim(params[k] if k < len(params) else '', style)
            arg = args[k]
            if arg[0] == 'lit':
                return self.verbatim(arg[1], style)
            if arg[0] == 'use':
                return self.use_inner(arg[1], style)
            if arg[0] == 'param':
                return param_box(self.param_name_in_context(arg[1]))
            begin, end = self.delimiters(style)[:2]
            return begin + self.plain_parts(arg[1].parts) + end
        return self.name_tex(use.name.key, fill)

    def plain_parts(self, parts):
        """An embedded scrap argument, as plain text (parameters by their names)."""
        out = []
        for p in parts:
            if type(p) is str:
                out.append(p)
            elif p[0] == 'param':
                out.append(self.param_name_in_context(p[1]))
            elif p[0] == 'use':
                out.append(self.tool.quoted_use(p[1]))
        return ''.join(out)

    def param_name_in_context(self, n):
        params = self.current_params
        return params[n - 1] if params and n <= len(params) else ''

    def use_inner(self, use, style):
        """$\\langle$ name refs $\\rangle$ of a use (and the old form's arguments)."""
        self.check_abbreviation(use)
        old = ''.join(self.old_argument(scrap, k) for k, scrap in enumerate(use.old_args))
        if old:
            old += ' ) '
        return '$\\langle\\,${\\itshape %s}\\nobreak\\ %s{\\footnotesize %s}$\\,\\rangle$' % (
            self.use_name(use, style), old, self.use_refs(use.name))

    def old_argument(self, scrap, k):
        """An argument of the old form, set as a scrap of its own (one in the running
        text has no number)."""
        ref = '%s\\label{scrap%d}' % (self.label(scrap.num), scrap.num) if scrap.num else '?'
        return '%s{\\footnotesize %s\n }%s' % (',' if k else '(', ref,
                                                self.scrap_text(scrap.parts, '{', True, None))

    def check_abbreviation(self, use):
        """The weave looks an abbreviation up again, among all names of the web."""
        if use.abbreviated is None:
            return
        prefix, sector = use.abbreviated
        if len([n for n in self.web.space(sector).with_prefix(prefix) if not n.prefix_only]) > 1:
            warn_ambiguous(prefix, use.file, use.line)

    # -- scraps -----------------------------------------------------------------------

    def delimiters(self, style):
        """nuweb's strings for one line of a scrap: begin, end, an escape character,
        line prefix, line suffix."""
        esc = self.esc
        if style == '{':
            verb = self.verb + esc
            return verb, esc, esc + '{\\tt ' + esc + '}' + verb, '\\mbox{}', '\\\\'
        if style == '[':
            return '', '', esc, '', ''
        return '$', '$', esc, '', ''

    def scrap_text(self, parts, style, boxed, params):
        """A scrap body set in its style; boxed: a definition's lines (\\mbox{} ... \\\\,
        uses in an \\hbox), not a scrap in the running text.  params: the parameter
        names of the fragment, None where there are none."""
        begin, end, escaped, prefix, suffix = self.delimiters(style)
        if not boxed:
            prefix = suffix = ''
        newline = end + suffix + '\n' + prefix + begin
        body = [prefix, begin]
        col = 0
        bold = False
        for p in parts:
            if type(p) is str:
                if bold:
                    body.append(p)
                    continue
                for k, seg in enumerate(p.split('\n')):
                    if k:
                        body.append(newline)
                        col = 0
                    if seg:
                        if '\t' in seg:
                            seg = expand_tabs(seg, col)
                        col += len(seg)
                        body.append(seg.replace(self.esc, escaped))
                continue
            kind = p[0]
            if kind == 'use':
                inner = self.use_inner(p[1], style)
                body.append(end + ('\\hbox{%s}' % inner if boxed else inner) + begin)
            elif kind == 'param':
                n = p[1]
                if params and n <= len(params):
                    body.append(end + param_box(params[n - 1]) + begin)
                else:
                    body.append('%s%d' % (escaped, n))
            elif kind == 'f':
                body.append(end + '\\hbox{\\sffamily\\slshape file name}' + begin)
            elif kind == 't':
                body.append(end + '\\hbox{\\sffamily\\slshape fragment title}' + begin)
            elif kind == 'comment':
                body.append(end + '\\hbox{\\sffamily\\slshape (Comment)}' + begin)
            elif kind == 'label':
                body.append(self.label_text(p[1]))
            elif kind == 'v':
                body.append(self.tool.version.replace(self.esc, escaped))
            elif kind == 'us':
                body.append('}' + begin if bold else end + '\\hbox{\\sffamily\\bfseries ')
                bold = not bold
            # 'nlc' (@%) drops the comment and its newline; 'hash' prints nothing
        body.append(end)
        return ''.join(body)

    def label_text(self, name):
        return self.tool.label_text(name, self.label)

    def begin_scrap(self, scrap, out):
        if scrap.big:
            if self.in_block:
                self.end_block(out)
            out.append('\\begin{flushleft} \\small')
        elif self.in_block:
            out.append('\\par\\vspace{\\baselineskip}\n')
        else:
            self.start_block(out)
        out.append('\\label{scrap%d}\\raggedright\\small\n' % scrap.num)

    def start_block(self, out):
        out.append('\\begin{flushleft} \\small\n\\begin{minipage}{\\linewidth}')
        self.in_block = True

    def end_block(self, out):
        out.append('\\end{minipage}\\vspace{4ex}\n\\end{flushleft}\n')
        self.in_block = False

    def scrap(self, scrap, out):
        name = scrap.name
        lab = self.label(scrap.num)
        esc = self.esc
        self.begin_scrap(scrap, out)
        if scrap.kind == 'o':
            out.append('\\NWtarget{nuweb%s}{} \\verb%s"%s"%s\\nobreak\\ {\\footnotesize {%s}}$\\equiv$\n'
                       % (lab, esc, name.key, esc, lab))
        else:
            out.append('\\NWtarget{nuweb%s}{} $\\langle\\,${\\itshape %s}\\nobreak\\ '
                       '{\\footnotesize {%s}}$\\,\\rangle\\equiv$\n' % (lab, self.def_name(name), lab))
        out.append('\\vspace{-1ex}\n\\begin{list}{}{} \\item\n')
        self.current_params = name.params if scrap.kind != 'o' else ()
        parts = scrap.parts if scrap.woven_parts is None else scrap.woven_parts
        out.append(self.scrap_text(parts, scrap.style, True, self.current_params))
        out.append('{\\NWsep}\n')
        out.append('\\end{list}\n\\vspace{-1.5ex}\n\\footnotesize\n' + LIST_START + '\n')
        defs = [s.num for s in name.defs]
        if scrap.kind == 'o':
            if len(defs) > 1 and not self.tool.no_file_refs:
                out.append('\\item \\NWtxtFileDefBy\\ %s.\n' % self.refs(defs))
        else:
            if len(defs) > 1:
                out.append('\\item \\NWtxtMacroDefBy\\ %s.\n' % self.refs(defs))
            if name.uses:
                out.append('\\item \\NWtxtMacroRefIn\\ %s.\n' % self.refs(name.uses))
            else:
                out.append('\\item {\\NWtxtMacroNoRef}.\n')
                warn('<%s> never referenced.' % name.key)
        self.identifier_refs(scrap, out)
        out.append('\n\\item{}\n\\end{list}\n')
        if scrap.big:
            out.append('\\vspace{4ex}\n\\end{flushleft}\n')
        else:
            self.end_block(out)

    def identifier_refs(self, scrap, out):
        esc = self.esc
        if scrap.def_idents:
            items = []
            for ident in scrap.def_idents:
                others = [num for num in ident.uses if num != scrap.num]
                refs = self.refs(others) if others else '\\NWtxtIdentsNotUsed'
                items.append('\\verb%s%s%s\\nobreak\\ %s' % (esc, ident.word, esc, refs))
            out.append('\\item \\NWtxtIdentsDefed\\nobreak\\  %s.' % ', '.join(items))
        if scrap.use_idents:
            items = ['\\verb%s%s%s\\nobreak\\ %s' % (esc, i.word, esc,
                                                     self.refs(i.defs) if i.defs else '\\NWnotglobal')
                     for i in scrap.use_idents]
            out.append('\\item \\NWtxtIdentsUsed\\nobreak\\  %s.' % ', '.join(items))

    # -- indices ------------------------------------------------------------------------

    def index_list(self, entries, out):
        out.append('\n{\\small' + LIST_START + '\n')
        out.extend(entries)
        out.append('\\end{list}}')

    def file_index(self, sector, out):
        files = sorted(self.web.files.values(), key=lambda n: sort_key(n.key))
        if not files:
            return
        entries = []
        for name in files:
            defs = [s.num for s in name.defs]
            entries.append('\\item \\verb%s"%s"%s {\\footnotesize {\\NWtxtDefBy} %s%s}\n'
                           % (self.esc, name.key, self.esc, self.refs(defs), self.list_end(defs)))
        self.index_list(entries, out)

    def fragment_index(self, sector, out):
        in_sector = [n for n in self.web.name_list if n.sector == sector]
        if not in_sector:
            out.append('None.\n')
            return
        dangling = self.tool.dangling
        names = sorted((n for n in in_sector if n.defs or (dangling and n.uses)),
                       key=lambda n: sort_key(n.key))
        entries = []
        for name in names:
            defs = self.refs([s.num for s in name.defs]) if name.defs else '?'
            if name.uses:
                used = '{\\NWtxtRefIn} %s%s' % (self.refs(name.uses), self.list_end(name.uses))
            else:
                used = '{\\NWtxtNoRef}.'
            entries.append('\\item $\\langle\\,$%s\\nobreak\\ {\\footnotesize %s}$\\,\\rangle$ '
                           '{\\footnotesize %s}\n' % (self.def_name(name), defs, used))
        self.index_list(entries, out)

    def identifier_index(self, sector, out):
        idents = sorted((i for i in self.web.idents.values() if i.sector == sector),
                        key=lambda i: sort_key(i.word))
        if not idents:
            return
        entries = []
        for ident in idents:
            if not ident.uses and not self.tool.dangling:
                continue
            entries.append('\\item \\verb%s%s%s: %s.\n' % (self.esc, ident.word, self.esc,
                                                         self.identifier_entry(ident)))
        self.index_list(entries, out)

    def identifier_entry(self, ident):
        """Uses and (underlined) definitions, merged as nuweb merges its two lists."""
        uses, defs = ident.uses, ident.defs
        if not uses:
            lab = self.label(defs[0])
            rest = self.marked_refs([(num, True) for num in defs[1:]])
            return '(\\underline{\\NWlink{nuweb%s}{%s}})%s' % (lab, lab, ', ' + rest if rest else '')
        items = []
        i = j = 0
        while i < len(uses) or j < len(defs):
            if i < len(uses) and (j == len(defs) or uses[i] < defs[j]):
                items.append((uses[i], False))
                i += 1
            else:
                if i < len(uses) and uses[i] == defs[j]:
                    i += 1
                items.append((defs[j], True))
                j += 1
        return self.marked_refs(items)

    # -- the document -----------------------------------------------------------------

    def document(self):
        tool = self.tool
        if tool.hyperlinks:
            target, link = r'\hypertarget{#1}{#2}', r'\hyperlink{#1}{#2}'
        else:
            target, link = '#2', '#2'
        use_hyper = ('\\usepackage[%s]{hyperref}' % tool.hyper_options) if tool.hyper_options else ''
        out = [PREAMBLE % (target, link, use_hyper)]
        indices = {'f': self.file_index, 'm': self.fragment_index, 'u': self.identifier_index}
        for item in self.web.doc:
            kind = item[0]
            if kind == 'text':
                out.append(item[1])
            elif kind == 'scrap':
                self.scrap(item[1], out)
            elif kind == 'index':
                indices[item[1]](item[2], out)
            elif kind == 'textuse':
                out.append(tool.text_use(item[1]))
            elif kind == 'inline':
                self.current_params = None
                out.append(self.scrap_text(item[1].parts, item[1].style, False, None))
            elif kind == 'version':
                out.append(tool.version)
            elif kind == 'label':
                out.append(self.label_text(item[1]))
            elif kind == 'block':
                if self.in_block:
                    self.end_block(out)
                else:
                    self.start_block(out)
            elif kind == 'escape':
                self.esc = item[1]
            elif kind == 'warn':
                warn(item[1])
        return ''.join(out)


def param_box(name):
    """A parameter's name, set apart; TeX's $ _ ^ # in it are escaped."""
    return '\\hbox{\\slshape\\sffamily %s\\/}' % re.sub(r'([$_^#])', r'\\\1', name)


# ---------------------------------------------------------------------------
# Output files
# ---------------------------------------------------------------------------

def temp_path(folder):
    """A fresh temporary file name nw000000, nw000001, ... in folder."""
    k = 0
    while True:
        path = os.path.join(folder, 'nw%06d' % k)
        try:
            fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
            return fd, path
        except FileExistsError:
            k += 1


def write_output(path, text, always_replace, verbose):
    """Write text to path through a temporary file; keep path untouched when equal."""
    folder = os.path.dirname(path) or '.'
    os.makedirs(folder, exist_ok=True)
    data = text.encode('utf-8', 'surrogateescape')
    fd, tmp = temp_path(folder)
    if verbose:
        warn_plain('writing %s [%s]' % (path, tmp))
    try:
        with os.fdopen(fd, 'wb') as f:
            f.write(data)
        if not always_replace:
            try:
                with open(path, 'rb') as f:
                    if f.read() == data:
                        os.unlink(tmp)
                        return
            except OSError:
                pass
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


# ---------------------------------------------------------------------------
# The program
# ---------------------------------------------------------------------------

class Tool:
    """One run of nuweb over one web, with the command line's options."""

    def __init__(self):
        self.weave = True             # -t turns it off
        self.tangle = True            # -o turns it off
        self.always_replace = False   # -c
        self.numbered = False         # -n
        self.no_file_refs = False     # -s
        self.verbose = False          # -v
        self.xref = False             # -x
        self.listings = False         # -l
        self.hyperlinks = False       # -r, -h
        self.hyper_options = ''       # -h options
        self.dangling = False         # -d: list used but undefined fragments in @m
        self.include_dirs = []        # -I
        self.version = 'no version'   # -V
        self.prefix = None            # -p
        self.web = None
        self._labels = None
        self.aux_path = ''

    def labels(self):
        if self._labels is None:
            self._labels = Labels(self.web, self.numbered, self.aux_path)
        return self._labels

    def out_path(self, name):
        return os.path.join(self.prefix, name) if self.prefix else name

    def title(self, use, with_label, env=None):
        """A use as plain text (for comments and @t): args quoted, nested uses in <>;
        env: the parameters of the scrap the use stands in."""
        if use is None:
            return ''
        pieces = use.name.key.split(PLACEHOLDER)
        out = [pieces[0]]
        params = use.name.params
        for k, piece in enumerate(pieces[1:]):
            arg = use.args[k] if k < len(use.args) else ('lit', params[k] if k < len(params) else '')
            if arg[0] == 'param':
                arg = env[arg[1] - 1][0] if env and arg[1] <= len(env) else ('lit', '')
            if arg[0] == 'lit':
                out.append("'%s'" % arg[1])
            elif arg[0] == 'use':
                out.append('<%s>' % self.title(arg[1], False, env))
            else:
                out.append('{%s}' % argument_text(arg[1].parts, env))
            out.append(piece)
        text = ''.join(out)
        if with_label and use.name.defs:
            text += ' ' + self.labels().label(use.name.defs[0].num)
        return text

    def label_text(self, name, label=None):
        """@x name @x: the reference of the label's scrap and the label's number in it."""
        if name not in self.web.labels:
            warn_plain("Can't find label %s." % name)
            return ''
        num, seq = self.web.labels[name]
        return '%s-%02d' % ((label or self.labels().label)(num), seq)

    def text_use(self, use):
        """A use in the running text: the fragment's expansion, as plain text."""
        tangler = Tangler(self, set(), '')
        if use.name.defs:
            Tangler.run(tangler.use(use, '', None, new_line()))
        return tangler.result()

    def quoted_use(self, use):
        """An undefined fragment, written as it was: @<name 'arg'@>."""
        return '@<' + self.title(use, False) + '@>'

    def run(self, source):
        if '.' not in os.path.basename(source):
            source += '.w'
        if not os.path.isfile(source):
            raise Fatal("couldn't open %s" % source)
        if self.verbose:
            warn_plain('reading %s' % source)
        reader = Reader(self.include_dirs)
        tokens = reader.read(source, source)
        web = self.web = Web()
        Parser(tokens, web).parse()
        record_uses(web)
        base = os.path.splitext(os.path.basename(source))[0]
        folder = self.prefix if self.prefix else '.'
        tex_path = os.path.join(folder, base + '.tex')
        self.aux_path = os.path.join(folder, base + '.aux')
        if self.weave:
            record_identifiers(web)
            text = Weaver(self).document()
            if self.verbose:
                warn_plain('writing %s' % tex_path)
            # like nuweb, the .tex is written on every run (but never half-written)
            write_output(tex_path, text, True, False)
        if self.tangle:
            for name in sorted(web.files.values(), key=lambda n: sort_key(n.key)):
                self.write_file(name)

    def write_file(self, name):
        tangler = Tangler(self, name.flags, name.key)
        path = self.out_path(name.key)
        try:
            Tangler.run(tangler.fragment(name.defs, '', None))
        except Fatal:
            # nuweb 1.60 leaves the partial temporary file behind (the corpus records it)
            folder = os.path.dirname(path) or '.'
            os.makedirs(folder, exist_ok=True)
            fd, tmp = temp_path(folder)
            with os.fdopen(fd, 'wb') as f:
                f.write(tangler.result().encode('utf-8', 'surrogateescape'))
            raise
        write_output(path, tangler.result(), self.always_replace, self.verbose)


# The one-letter switches: the attribute of `Tool` each one sets, and its value.
SWITCHES = {
    'c': ('always_replace', True), 'd': ('dangling', True), 'n': ('numbered', True),
    'o': ('tangle', False), 's': ('no_file_refs', True), 't': ('weave', False),
    'v': ('verbose', True), 'x': ('xref', True), 'l': ('listings', True), 'r': ('hyperlinks', True),
}


def parse_args(argv, tool):
    """nuweb's command line: flag groups first, then file names."""
    k = 0
    while k < len(argv) and argv[k].startswith('-') and len(argv[k]) > 1:
        group = argv[k]
        k += 1
        j = 1
        while j < len(group):
            c = group[j]
            j += 1
            if c in 'IVph':
                value = group[j:]
                if not value and k < len(argv):
                    value = argv[k]
                    k += 1
                j = len(group)
                if c == 'I':
                    tool.include_dirs.append(value)
                elif c == 'V':
                    tool.version = value
                elif c == 'p':
                    tool.prefix = value
                else:
                    tool.hyperlinks = True
                    tool.hyper_options = value
            elif c in SWITCHES:
                attribute, value = SWITCHES[c]
                setattr(tool, attribute, value)
            else:
                warn(USAGE_FLAGS)
    return argv[k:]


def main(argv):
    template = Tool()
    files = parse_args(argv, template)
    if not files:
        warn(USAGE_FILE)
        return 255
    try:
        for source in files:
            tool = Tool()
            tool.__dict__.update({k: v for k, v in template.__dict__.items()
                                  if k not in ('web', '_labels')})
            tool.run(source)
    except Fatal as error:
        warn(str(error))
        return 255
    except OSError as error:
        warn("can't write %s: %s" % (error.filename, error.strerror) if error.filename
             else str(error))
        return 255
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
