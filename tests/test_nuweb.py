"""Tests of tools/nuweb.py beyond the conformance corpus.

Each test writes a small web into a temporary folder and runs the tool as a
program (``python tools/nuweb.py ...``), the way the Makefile does, then looks
at the files it wrote, its messages and its exit status.
"""

import os
import subprocess
import sys
import time

import pytest

TOOL = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'tools', 'nuweb.py')


def nuweb(folder, *args):
    """Run the tool in folder; returns (exit status, stderr text)."""
    done = subprocess.run([sys.executable, TOOL, *args], cwd=folder, capture_output=True,
                          text=True, errors='surrogateescape', env={**os.environ, 'LC_ALL': 'C'})
    return done.returncode, done.stderr


def web(folder, text, name='web.w'):
    path = folder / name
    path.write_bytes(text.encode('utf-8'))
    return path


def tangle(folder, text, *flags):
    """Tangle a web (scraps numbered, for @x labels); returns {output name: text} of the
    files it wrote."""
    web(folder, text)
    before = {p for p in folder.rglob('*') if p.is_file()}
    status, err = nuweb(folder, '-t', '-n', *flags, 'web.w')
    assert status == 0, err
    return {str(p.relative_to(folder)): p.read_text() for p in folder.rglob('*')
            if p.is_file() and p not in before}


# --- what small webs tangle to ---------------------------------------------------

# Each case: a web, the output file to read, and the text it must hold.
TANGLED = [
    pytest.param('@o a.py\n@{def f():\n    @<Body@>\n@}\n'
                 '@d Body\n@{x = 1\nreturn x@}\n',
                 'a.py', 'def f():\n    x = 1\n    return x\n',
                 id='use_is_indented_to_its_column'),
    pytest.param('@o a.py\n@{def f():\n    @<Body@>\n    return 1\n@}\n'
                 '@d Body\n@{x = 1\n@}\n',
                 'a.py', 'def f():\n    x = 1\n    \n    return 1\n',
                 id='fragment_ending_in_newline_leaves_indentation_only_line'),
    pytest.param('@o a.py\n@{def f():\n    @<Body@>\n    return 1\n@}\n'
                 '@d Body\n@{x = 1@}\n',
                 'a.py', 'def f():\n    x = 1\n    return 1\n',
                 id='fragment_without_final_newline_leaves_no_blank_line'),
    pytest.param('@o a.py\n@{class A:\n    @<Methods@>\n@}\n'
                 '@d Methods\n@{def f(self):\n\n    @<Inner@>@}\n'
                 '@d Inner\n@{a = 1\nb = 2@}\n',
                 'a.py', 'class A:\n    def f(self):\n\n        a = 1\n        b = 2\n',
                 id='empty_lines_stay_empty_and_nesting_adds_up'),
    pytest.param('@o a.txt\n@{x = @<Two@>;\n@}\n@d Two\n@{one\ntwo@}\n',
                 'a.txt', 'x = one\n    two;\n',
                 id='use_after_code_indents_to_the_use_column'),
    pytest.param('@o a.c\n@{{\n    @<Body@>\n}\n@}\n'
                 '@d Body\n@{a();\n@##ifdef X\nb();@}\n',
                 'a.c', '{\n    a();\n#ifdef X\n    b();\n}\n',
                 id='at_hash_suppresses_the_indentation'),
    pytest.param('@o a.txt\n@{  @<T@>\n@}\n@d T\n@{1\t2\nab@@\tc@}\n',
                 'a.txt', '  1       2\n  ab@     c\n',
                 id='tabs_expand_relative_to_the_fragment_margin'),
    pytest.param('@o a.txt\n@{@<Compute the...@>\n@}\n'
                 '@d Compute the sum\n@{sum@}\n@d Compute...\n@{ more@}\n',
                 'a.txt', 'sum more\n',
                 id='abbreviated_use_and_definition_name_one_fragment'),
    pytest.param('@o a.txt\n@{@<Helper for...@>/@<Helper for rounding numbers@>\n@}\n'
                 '@d Helper for rounding...\n@{h@}\n',
                 'a.txt', 'h/h\n',
                 id='abbreviation_learnt_before_the_full_name'),
    pytest.param("@o a.txt\n@{@<Move @'box@' to @'shelf@'@>\n@<Move @'cup@'...@>\n@}\n"
                 "@d Move @'thing@' to @'place@'\n@{move(@1, @2)@}\n",
                 'a.txt', 'move(box, shelf)\nmove(cup, place)\n',
                 id='parameters_take_arguments_and_default_to_their_names'),
    pytest.param("@o a.txt\n@{@<Log @'x@'@>\n@}\n"
                 "@d Log @'what@'\n@{@<Wrap @<Name@> and @{f(@1)@}@>@}\n"
                 "@d Wrap @'a@' and @'b@'\n@{[@1|@2]@}\n@d Name\n@{n@}\n",
                 'a.txt', '[n|f(x)]\n',
                 id='arguments_can_be_fragments_and_scraps_in_the_callers_context'),
    pytest.param('@o a.txt\n@{@<Größe berechnen@>\n@}\n@d Größe berechnen\n@{g = 1@}\n',
                 'a.txt', 'g = 1\n',
                 id='non_ascii_fragment_names_work_in_definitions_and_uses'),
    pytest.param('@c A block comment,\nin two lines.\n\n@o a.c -cc\n@{a;\n  @c\nb;\n@}\n',
                 'a.c', 'a;\n  /* A block comment, in two lines.\n   */\nb;\n',
                 id='block_comment_goes_where_at_c_stands'),
    pytest.param('@r#\n#o a.txt\n#{mail @ home #<F#> ##\n#}\n#d F\n#{f#}\n',
                 'a.txt', 'mail @ home f #\n',
                 id='at_r_changes_the_escape_character'),
    pytest.param('@o a.txt\n@{@<Pair@(left@,@<Right@>@)@>\n@}\n'
                 '@d Pair\n@{(@1, @2)@}\n@d Right\n@{r@}\n',
                 'a.txt', '(left, r)\n',
                 id='old_style_arguments_are_scraps'),
    pytest.param('@o a.txt\n@{@<F@> @<+G@>\n@}\n@d F\n@{base@}\n'
                 '@s\n@d F\n@{local@}\n@d+ G\n@{global @<F@>@}\n@o a.txt\n@{@<F@> @<+G@>\n@}\n@S\n',
                 'a.txt', 'base global local\nlocal global local\n',
                 id='sectors_keep_names_apart_and_plus_makes_them_global'),
    pytest.param('@o a.txt\n@{x = 1 @xone@x\ny = 2 @xtwo@x\n@}\n',
                 'a.txt', 'x = 1 1-01\ny = 2 1-02\n',
                 id='at_x_labels_expand_to_scrap_and_number'),
    pytest.param('@o a.txt\n@{f @{ g @} h\n@}\n',
                 'a.txt', 'f { g } h\n',
                 id='braces_inside_a_scrap_nest'),
    pytest.param("@o a.txt\n@{@<Q@>\n@}\n@q Q\n@{@<Put...@> @f@}\n@d Put @'x@' here\n@{@1@}\n",
                 'a.txt', "@<Put @'x@' here@> @f\n",
                 id='quoted_fragment_writes_full_names_of_abbreviated_uses'),
    pytest.param("@o a.c -cc\n@{@<Outer @'abc@'@>\n@}\n@d Outer @'A@'\n@{@<Inner @{x@1y@}@>\n@}\n"
                 "@d Inner @'S@'\n@{<@1>@}\n",
                 'a.c', "/* Outer 'abc' */\n/* Inner {xabcy} */\n<xabcy>\n\n",
                 id='comment_shows_an_embedded_argument_with_the_callers_arguments'),
    pytest.param("@o a.txt\n@{@<Outer @'v@'@>\n@}\n@d Outer @'A@'\n@{@<Inner @1@>@}\n"
                 "@d Inner @'S@'\n@{[@1]@}\n",
                 'a.txt', '[v]\n',
                 id='a_parameter_passes_on_as_an_argument'),
    pytest.param('@o a.txt\n@{  x = @s@<B@>\n@}\n@d B\n@{1\n2@}\n',
                 'a.txt', '  x = 1\n2\n',
                 id='at_s_drops_the_indentation_of_the_next_use'),
]


@pytest.mark.parametrize('text, output, expected', TANGLED)
def test_a_small_web_tangles_to_the_expected_text(tmp_path, text, output, expected):
    assert tangle(tmp_path, text)[output] == expected


# --- an ambiguous abbreviation -----------------------------------------------------

def test_ambiguous_abbreviation_warns_with_file_and_line(tmp_path):
    web(tmp_path, '@d Set up the window\n@{w@}\n@d Set up the printer\n@{p@}\n'
                  '@o a.txt\n@{@<Set up...@>\n@}\n')
    status, err = nuweb(tmp_path, '-t', 'web.w')
    assert status == 0
    assert err == 'nuweb: ambiguous prefix @<Set up ...@> (web.w, line 6)\n'
    assert (tmp_path / 'a.txt').read_text() == 'w\n'


# --- output files: mtime, temporary files, folders -------------------------------------------

def test_unchanged_output_keeps_its_mtime_and_changed_one_is_replaced(tmp_path):
    web(tmp_path, '@o same.txt\n@{same@}\n@o ver.txt\n@{v @v@}\n')
    assert nuweb(tmp_path, '-t', '-V', '1', 'web.w')[0] == 0
    old = time.time() - 1000
    for name in ('same.txt', 'ver.txt'):
        os.utime(tmp_path / name, (old, old))
    assert nuweb(tmp_path, '-t', '-V', '2', 'web.w')[0] == 0
    assert os.path.getmtime(tmp_path / 'same.txt') == pytest.approx(old, abs=1)
    assert os.path.getmtime(tmp_path / 'ver.txt') > old + 500
    assert (tmp_path / 'ver.txt').read_text() == 'v 2'
    assert not list(tmp_path.glob('nw*'))


def test_flag_c_replaces_unchanged_outputs(tmp_path):
    web(tmp_path, '@o same.txt\n@{same@}\n')
    assert nuweb(tmp_path, '-t', 'web.w')[0] == 0
    old = time.time() - 1000
    os.utime(tmp_path / 'same.txt', (old, old))
    assert nuweb(tmp_path, '-t', '-c', 'web.w')[0] == 0
    assert os.path.getmtime(tmp_path / 'same.txt') > old + 500


def test_missing_output_folders_are_created_without_leftovers(tmp_path):
    out = tangle(tmp_path, '@o pkg/sub/mod.py\n@{x = 1\n@}\n', '-p', 'build')
    assert out == {'build/pkg/sub/mod.py': 'x = 1\n'}


# --- malformed input --------------------------------------------------------------------------

def test_bad_at_sequence_is_fatal_with_file_and_line_and_writes_nothing(tmp_path):
    web(tmp_path, 'text\n@o bad.py\n@{class C:\n    @property\n    def f(self): pass\n@}\n')
    status, err = nuweb(tmp_path, 'web.w')
    assert status == 255
    assert err == 'nuweb: bad @ sequence p[112] (web.w, line 4)\n'
    assert sorted(p.name for p in tmp_path.iterdir()) == ['web.w']


def test_bad_at_sequence_in_an_included_file_names_that_file(tmp_path):
    web(tmp_path, 'line one\n@i part.w\n')
    web(tmp_path, '\n\nmail me@home\n', name='part.w')
    status, err = nuweb(tmp_path, 'web.w')
    assert status == 255
    assert err == 'nuweb: bad @ sequence h[104] (part.w, line 3)\n'


def test_recursion_is_fatal_and_leaves_the_target_untouched(tmp_path):
    web(tmp_path, '@o loop.txt\n@{@<A@>@}\n@d A\n@{a @<B@>@}\n@d B\n@{b @<A@>@}\n')
    status, err = nuweb(tmp_path, '-t', 'web.w')
    assert status == 255
    assert err == 'nuweb: recursive macro discovered involving <A>\n'
    assert not (tmp_path / 'loop.txt').exists()


def test_command_line_errors_exit_255(tmp_path):
    status, err = nuweb(tmp_path)
    assert status == 255 and err.startswith('nuweb: expected a file name.')
    status, err = nuweb(tmp_path, 'missing.w')
    assert (status, err) == (255, "nuweb: couldn't open missing.w\n")


# --- the deliberate departures from nuweb 1.60 ---------------------------------------------------

def test_lines_longer_than_500_columns_are_fine(tmp_path):
    long = 'x' * 600
    out = tangle(tmp_path, '@o a.txt\n@{' + ' ' * 450 + '@<L@>\n@}\n@d L\n@{' + long + '\n' + long + '@}\n')
    assert out['a.txt'] == ' ' * 450 + long + '\n' + ' ' * 450 + long + '\n'


def test_crlf_input_is_read_as_line_ends(tmp_path):
    text = '@o a.py\r\n@{def f():\r\n    @<Body@>\r\n@}\r\n@d Body\r\n@{return 1@}\r\n'
    web(tmp_path, '')
    (tmp_path / 'web.w').write_bytes(text.encode())
    assert nuweb(tmp_path, '-t', 'web.w')[0] == 0
    assert (tmp_path / 'a.py').read_bytes() == b'def f():\n    return 1\n'


# --- weaving: cross references and indices ----------------------------------------------------------

INDEX_WEB = r'''\documentclass{article}
\begin{document}
@o stack.py
@{class Stack:
    @<Methods@>
@| Stack @}
@d Methods
@{def push(self, item):
    self.items.append(item)
@| push items @}
@o use.py
@{s = Stack()
@}
\section*{Index}
@f
@m
@u
\end{document}
'''


def weave(folder, text, *flags):
    web(folder, text)
    status, err = nuweb(folder, '-o', *flags, 'web.w')
    assert status == 0, err
    return (folder / 'web.tex').read_text(), err


def test_identifier_index_underlines_definitions_and_sorts_without_case(tmp_path):
    tex, _ = weave(tmp_path, INDEX_WEB, '-n')
    index = tex[tex.index('\\section*{Index}'):]
    assert ('\\item \\verb@items@: \\underline{\\NWlink{nuweb2}{2}}.\n'
            '\\item \\verb@push@: \\underline{\\NWlink{nuweb2}{2}}.\n'
            '\\item \\verb@Stack@: \\underline{\\NWlink{nuweb1}{1}}\\NWlink{nuweb3}{, 3}.\n') in index
    assert ('\\item \\verb@"stack.py"@ {\\footnotesize {\\NWtxtDefBy} \\NWlink{nuweb1}{1}.}\n'
            '\\item \\verb@"use.py"@ {\\footnotesize {\\NWtxtDefBy} \\NWlink{nuweb3}{3}.}\n') in index
    assert ('\\item $\\langle\\,$Methods\\nobreak\\ {\\footnotesize \\NWlink{nuweb2}{2}}$\\,\\rangle$ '
            '{\\footnotesize {\\NWtxtRefIn} \\NWlink{nuweb1}{1}.}\n') in index


def test_scrap_footer_lists_defined_and_used_identifiers(tmp_path):
    tex, _ = weave(tmp_path, INDEX_WEB, '-n')
    assert ('\\item \\NWtxtIdentsDefed\\nobreak\\  \\verb@Stack@\\nobreak\\ \\NWlink{nuweb3}{3}.\n'
            '\\item{}') in tex
    assert '\\item \\NWtxtIdentsUsed\\nobreak\\  \\verb@Stack@\\nobreak\\ \\NWlink{nuweb1}{1}.\n' in tex


def test_identifier_use_needs_whole_word_or_operator(tmp_path):
    tex, _ = weave(tmp_path, '@o a.c\n@{int n;\n@| n <=> @}\n@o b.c\n@{nn = n1 + n; a <=>= b;\n@}\n'
                   '@o c.c\n@{a <=> b;\n@}\n@u\n', '-n')
    index = tex[tex.index('\\item \\verb@<=>@'):]
    assert index.startswith('\\item \\verb@<=>@: \\underline{\\NWlink{nuweb1}{1}}\\NWlink{nuweb3}{, 3}.\n'
                            '\\item \\verb@n@: \\underline{\\NWlink{nuweb1}{1}}\\NWlink{nuweb2}{, 2}.\n')


def test_page_numbers_from_the_aux_file_get_letters(tmp_path):
    (tmp_path / 'web.aux').write_text('\\relax\n\\newlabel{scrap1}{{1}{4}}\n'
                                      '\\newlabel{scrap2}{{1}{4}}\n\\newlabel{scrap3}{{2}{7}{x}{y}{}}\n')
    tex, err = weave(tmp_path, INDEX_WEB)
    assert err == ''
    assert '\\NWtarget{nuweb4a}{} \\verb@"stack.py"@' in tex
    assert '\\NWtarget{nuweb4b}{} $\\langle\\,${\\itshape Methods}' in tex
    assert '\\NWtarget{nuweb7}{} \\verb@"use.py"@' in tex
    assert '\\verb@Stack@: \\underline{\\NWlink{nuweb4a}{4a}}\\NWlink{nuweb7}{, 7}.' in tex


def test_missing_aux_gives_question_marks_and_one_rerun_warning(tmp_path):
    tex, err = weave(tmp_path, INDEX_WEB)
    assert err == "nuweb: you'll need to rerun nuweb after running latex\n"
    assert '\\NWtarget{nuweb?}{}' in tex


def test_hyperref_flag_defines_links(tmp_path):
    tex, _ = weave(tmp_path, INDEX_WEB, '-n', '-r')
    assert tex.startswith('\\newcommand{\\NWtarget}[2]{\\hypertarget{#1}{#2}}\n'
                          '\\newcommand{\\NWlink}[2]{\\hyperlink{#1}{#2}}\n')


def test_flag_h_enables_links_and_passes_hyperref_options(tmp_path):
    tex, _ = weave(tmp_path, INDEX_WEB, '-n', '-h', 'hidelinks')
    assert '\\newcommand{\\NWlink}[2]{\\hyperlink{#1}{#2}}\n' in tex
    assert '\\newcommand{\\NWuseHyperlinks}{\\usepackage[hidelinks]{hyperref}}\n' in tex


def test_flag_d_lists_dangling_fragments_in_the_fragment_index(tmp_path):
    text = '@o a.txt\n@{@<Missing@>@}\n@m\n'
    plain, _ = weave(tmp_path, text, '-n')
    dangling, err = weave(tmp_path, text, '-n', '-d')
    assert 'Missing\\nobreak' not in plain
    assert ('\\item $\\langle\\,$Missing\\nobreak\\ {\\footnotesize ?}$\\,\\rangle$ '
            '{\\footnotesize {\\NWtxtRefIn} \\NWlink{nuweb1}{1}.}\n') in dangling
    assert err == 'nuweb: never defined <Missing>\n'


def test_an_include_loop_is_fatal(tmp_path):
    web(tmp_path, 'a\n@i web.w\n')
    status, err = nuweb(tmp_path, 'web.w')
    assert (status, err) == (255, 'nuweb: include nesting too deep (web.w, 2)\n')


def test_an_unwritable_output_is_a_message_not_a_traceback(tmp_path):
    (tmp_path / 'blocker').write_text('a file where a folder should be')
    web(tmp_path, '@o blocker/out.txt\n@{x@}\n')
    status, err = nuweb(tmp_path, '-t', 'web.w')
    assert status == 255
    assert err.startswith("nuweb: can't write blocker") and 'Traceback' not in err


def test_unterminated_scrap_is_fatal_and_writes_nothing(tmp_path):
    web(tmp_path, 'text\n@o a.txt\n@{never closed\n')
    status, err = nuweb(tmp_path, 'web.w')
    assert (status, err) == (255, 'nuweb: unexpect EOF in (web.w, 3)\n')
    assert sorted(p.name for p in tmp_path.iterdir()) == ['web.w']


# --- expansion depth ------------------------------------------------------------------------

def test_a_chain_of_5000_fragments_is_not_limited_by_the_python_stack(tmp_path):
    chain = ''.join('@d n%d\n@{@<n%d@>@}\n' % (k, k + 1) for k in range(5000))
    outputs = tangle(tmp_path, '@o a.txt\n@{@<n0@>\n@}\n' + chain + '@d n5000\n@{end@}\n')
    assert outputs['a.txt'] == 'end\n'


# --- errors of nuweb 1.60 ------------------------------------------------------------------

def test_a_definition_without_a_name_is_fatal(tmp_path):
    web(tmp_path, 'text\n@d\n@{abc@}\n')
    assert nuweb(tmp_path, 'web.w') == (255, 'nuweb: empty name (web.w, 3)\n')


def test_an_unknown_at_sequence_in_a_scrap_is_fatal(tmp_path):
    web(tmp_path, '@o a.txt\n@{a\n@d b@}\n')
    assert nuweb(tmp_path, 'web.w') == (255, 'nuweb: unexpected @d in scrap (web.w, 3)\n')


def test_a_scrap_in_the_running_text_that_never_ends_is_fatal(tmp_path):
    web(tmp_path, 'Text @{x\n\ny')
    assert nuweb(tmp_path, 'web.w') == (255, 'nuweb: unexpected EOF in text at (web.w, 3)\n')


def test_an_at_sequence_in_a_fragment_name_is_fatal(tmp_path):
    web(tmp_path, 'text\n@d a @< b\n@{x@}\n')
    assert nuweb(tmp_path, 'web.w') == (255, 'nuweb: unexpected @< in fragment definition name (web.w, 2)\n')


def test_a_label_defined_twice_is_reported(tmp_path):
    web(tmp_path, '@o a.txt\n@{@xa@x @xa@x@}\n')
    assert nuweb(tmp_path, '-t', 'web.w') == (0, 'Duplicate label a.\n')


def test_a_lone_at_sign_at_the_end_is_fatal(tmp_path):
    web(tmp_path, 'text @')
    # nuweb reads the end of the file (-1) as the code, and writes it as the byte 0xff
    assert nuweb(tmp_path, 'web.w') == (255, 'nuweb: bad @ sequence \udcff[-1] (web.w, line 1)\n')


def test_an_undefined_fragment_is_reported_once_when_tangling_and_weaving(tmp_path):
    web(tmp_path, '@o a.txt\n@{@<Missing@>\n@}\n')
    assert nuweb(tmp_path, '-n', 'web.w') == (0, 'nuweb: never defined <Missing>\n')
    assert nuweb(tmp_path, '-t', 'web.w') == (0, 'nuweb: macro never defined <Missing>\n')


def test_the_weave_warns_of_an_abbreviation_that_became_ambiguous(tmp_path):
    tex, err = weave(tmp_path, '@o a.txt\n@{@<ab...@>\n@}\n@d abc\n@{1@}\n@d abd\n@{2@}\n', '-n')
    assert err == ('nuweb: ambiguous prefix @<ab ...@> (web.w, line 2)\n'
                   'nuweb: <abd> never referenced.\n')


# --- weave details of nuweb 1.60 -------------------------------------------------------

def test_identifier_commands_declare_uses_and_exports(tmp_path):
    tex, _ = weave(tmp_path, '@o a.py\n@{def f(): pass\n@| f @+ g @}\n@o b.py\n@{pass\n@* f @}\n'
                   '@s\n@o c.py\n@{g()\n@- g @}\n@u\n@S\n@u\n@u+\n', '-n')
    assert '\\item \\NWtxtIdentsUsed\\nobreak\\  \\verb@f@\\nobreak\\ \\NWlink{nuweb1}{1}.' in tex
    assert ('\\item \\NWtxtIdentsDefed\\nobreak\\  \\verb@g@\\nobreak\\ \\NWtxtIdentsNotUsed.'
            '\\item \\NWtxtIdentsUsed\\nobreak\\  \\verb@g@\\nobreak\\ \\NWlink{nuweb1}{1}.') in tex
    # @u per sector: the local g; the base sector's f (the @* use comes before the
    # search's); the exported g
    assert '\\item \\verb@g@: \\underline{\\NWlink{nuweb3}{3}}.\n' in tex
    assert ('\\item \\verb@f@: \\underline{\\NWlink{nuweb1}{1}}\\NWlink{nuweb2}{, 2}'
            '\\NWlink{nuweb1}{, 1}.\n') in tex
    assert '\\item \\verb@g@: \\underline{\\NWlink{nuweb1}{1}}\\NWlink{nuweb3}{, 3}.\n' in tex


def test_each_scrap_defining_an_identifier_lists_the_others(tmp_path):
    tex, _ = weave(tmp_path, '@o a.py\n@{f = 1\n@| f @}\n@o b.py\n@{f = 2\n@| f @}\n', '-n')
    assert '\\verb@f@\\nobreak\\ \\NWlink{nuweb2}{2}.' in tex
    assert '\\verb@f@\\nobreak\\ \\NWlink{nuweb1}{1}.' in tex


def test_fragment_index_entry_used_in_several_scraps_ends_with_a_line_end(tmp_path):
    tex, _ = weave(tmp_path, '@o a.c\n@{@<x@>@}\n@o b.c\n@{@<x@>@}\n@d x\n@{y@}\n@m\n', '-n')
    assert '{\\NWtxtRefIn} \\NWlink{nuweb1}{1}\\NWlink{nuweb2}{, 2}.\n}\n' in tex


def test_index_order_passes_over_bars(tmp_path):
    tex, _ = weave(tmp_path, '@d Save |file| b\n@{@}\n@d Save file a\n@{@}\n@d Save |file| c\n@{@}\n@m\n', '-n')
    order = [tex.rindex('$\\langle\\,$Save ' + n) for n in ('file a', '|file| b', '|file| c')]
    assert order == sorted(order)


def test_parameters_in_the_weave(tmp_path):
    tex, _ = weave(tmp_path, "@d f\n@{a @1 b@}\n@d g @'$a_b@'\n@{[@1]@}\n", '-n')
    assert '\\mbox{}\\verb@a @{\\tt @}\\verb@1 b@{\\NWsep}' in tex
    assert '\\verb@[@\\hbox{\\slshape\\sffamily \\$a\\_b\\/}\\verb@]@' in tex


def test_a_scrap_in_the_running_text_typesets_its_uses(tmp_path):
    tex, _ = weave(tmp_path, "Text @{@<f @'k@'@>@} here.\n@d f @'key@'\n@{[@1]@}\n", '-n')
    assert ('Text \\verb@@$\\langle\\,${\\itshape f \\verb@k@}\\nobreak\\ '
            '{\\footnotesize \\NWlink{nuweb1}{1}}$\\,\\rangle$\\verb@@ here.') in tex


def test_block_comment_in_the_weave_shares_the_minipage_of_the_next_scrap(tmp_path):
    tex, _ = weave(tmp_path, '@c A comment.\n\n@o a.c\n@{@c\n@}\n', '-n')
    assert ('\\begin{minipage}{\\linewidth} A comment.\n\n\\par\\vspace{\\baselineskip}\n'
            '\\label{scrap1}') in tex
    assert '\\mbox{}\\verb@@\\hbox{\\sffamily\\slshape (Comment)}\\verb@@\\\\\n' in tex


def test_scrap_letters_pass_over_scraps_without_a_page(tmp_path):
    (tmp_path / 'web.aux').write_text('\\newlabel{scrap1}{{}{1}}\n\\newlabel{scrap2}{{}{1}}\n'
                                      '\\newlabel{scrap4}{{}{1}}\n')
    tex, _ = weave(tmp_path, "@o a.c\n@{@<Outer @'abc@'@>\n@}\n@d Outer @'A@'\n@{@<Inner @{x@1y@}@>\n@}\n"
                   "@d Inner @'S@'\n@{<@1>@}\n")
    assert '\\NWtarget{nuweb1c}{} $\\langle\\,${\\itshape Inner' in tex
