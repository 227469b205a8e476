\chapter{The player and export}
\label{chap:player}

An animation made in the editor is a project file: scenes, a time line
that places them one after another, and curves that move their parameters.
This chapter builds the program that shows such a film to people who do not
edit it, and the program that turns it into files:

\begin{verbatim}
python -m qde.player FILM.json [--size 640x360] [--loop] [--fullscreen]
                               [--start T] [--stats]
python -m qde.player FILM.json --frames DIR | --video FILE.mp4
                     [--fps 30000/1001] [--size WxH] [--range START:END]
                     [--jobs N] [--ffmpeg PATH]
\end{verbatim}

The first form opens a window and plays the film in real time; the second
needs no display at all and renders every frame, on the surfaceless EGL
context of Section~\ref{sec:headless}, into a numbered PNG sequence or an
H.264 video. The package \texttt{qde.player} belongs to the user-interface
layer, like the editor, but only its window touches Qt (through the door of
Section~\ref{sec:qt-door}); the export imports no Qt at all, so that it runs
on a machine that has no Qt libraries to load. Both forms draw with the
renderer of Chapter~\ref{chap:rendering} and take the film from the domain:
\texttt{Film(project)} answers, for any time $t$ on the time line, which
clip is showing and the compiled scene at that clip's own time.

Four decisions shape the code, and the sections below give the reasons.
Frame times are computed from frame numbers, never added up
(Section~\ref{sec:frame-arithmetic}). Every file is written under a
temporary name and renamed when it is complete, so that an interrupted
export leaves only finished frames (Section~\ref{sec:export-files}).
Frames are rendered by processes, not threads
(Section~\ref{sec:export-jobs}). And a range of frames is a half-open
interval of frame numbers, so that parts rendered apart join into the
whole without a frame missing or doubled
(Section~\ref{sec:frame-ranges}).

\section{Frame arithmetic}
\label{sec:frame-arithmetic}

A film of duration $d$ seconds exported at $f$ frames per second has
\[
  N = \operatorname{round}(d \cdot f)
\]
frames, and frame $i$ shows the film at
\[
  t_i = t_0 + \frac{i}{f}, \qquad 0 \le i < N,
\]
with $t_0 = 0$, the start of the time line. The rate is a rational number:
NTSC video runs at $30000/1001 \approx 29.97$ frames per second, which no
binary float holds exactly. The player therefore keeps $f$ as a
\texttt{fractions.Fraction}~\cite{python-fractions}, computes $i/f$
exactly and rounds once, when it converts $t_i$ to the float the renderer
takes. The alternative, $t \leftarrow t + 1/f$ at every frame, adds a
rounding error at every step; after an hour of film at 29.97 frames per
second the accumulated error is about $10^{-9}$\,s, and worse, frame $i$
would no longer be a function of $i$ alone. That is what makes the rest of
the chapter possible: a process that renders only frames 600 to 899 renders
them exactly as a process that started at frame 0 would, so frames can be
rendered in any order, by any number of processes, and an interrupted run
can skip the frames it already has. The rounding of $N$ is Python's
\texttt{round} of a \texttt{Fraction}, to the nearest integer, ties to the
even one.

The module \texttt{qde.player.timing} holds this arithmetic and the parsing
of the settings that feed it, as plain functions with no GL and no Qt.

@o qde/player/timing.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""Frame arithmetic of the player: rates, sizes, ranges and frame times."""

@<Import for the player's timing module@>


class PlayerError(ValueError):
    """A bad setting or a failed step of the player; the message is one line."""


class Interrupted(PlayerError):
    """The user stopped an export; the finished frames are kept."""


@<Read a frame rate as an exact fraction@>


@<Read a size of WIDTHxHEIGHT pixels@>


@<Count the frames of a film and time each one@>


@<Read a range of seconds or frames@>


@<Turn a range into the frame numbers it holds@>
@| PlayerError Interrupted @}

A rate may be written as an integer, a decimal or a ratio; \texttt{Fraction}
reads all three exactly (\texttt{"29.97"} is $2997/100$, not the float
nearest to it). Rates above 1000 frames per second are refused as the typing
errors they are.

@d Read a frame rate as an exact fraction
@{def parse_fps(text):
    """The rate in `text` ('30', '29.97', '30000/1001') as a positive Fraction."""
    try:
        fps = Fraction(str(text).strip())
    except (ValueError, ZeroDivisionError):
        raise PlayerError(f"--fps: expected a rate such as 30 or 30000/1001, "
                          f"got {text!r}") from None
    if not 0 < fps <= 1000:
        raise PlayerError(f"--fps: {text} is not a rate between 0 and 1000 "
                          "frames per second")
    return fps@| parse_fps @}

@d Read a size of WIDTHxHEIGHT pixels
@{def parse_size(text):
    """(width, height) from 'WIDTHxHEIGHT', each between 1 and 8192."""
    width, _, height = text.partition("x")
    if not (width.isdigit() and height.isdigit()
            and 0 < int(width) <= 8192 and 0 < int(height) <= 8192):
        raise PlayerError(f"--size: expected WIDTHxHEIGHT such as 640x360, "
                          f"got {text!r}")
    return int(width), int(height)@| parse_size @}

The frame count takes the duration as the float the time line stores;
\texttt{Fraction(d)} is that float's exact value, so the product is exact
and only the final rounding happens.

@d Count the frames of a film and time each one
@{def frame_count(duration, fps):
    """round(duration x fps): the number of frames of `duration` seconds."""
    return round(Fraction(duration) * fps)


def frame_time(index, fps, start=0):
    """t = start + index / fps, computed exactly and rounded once to a float."""
    return float(Fraction(start) + Fraction(index) / fps)@| frame_count frame_time @}

\section{Ranges of frames}
\label{sec:frame-ranges}

A long film is rendered faster by many machines, each rendering a part.
\texttt{--range START:END} names the part, and each bound is either a time
in seconds (\texttt{2.5}) or a frame number with the suffix \texttt{f}
(\texttt{60f}); an empty bound is the start or the end of the film, so
\texttt{:5} and \texttt{60f:} are ranges too. A range is half-open, like a
clip on the time line: it holds the frames $i$ with
\[
  \text{START} \le t_i < \text{END},
  \quad\text{that is}\quad
  \lceil \text{START} \cdot f \rceil \le i < \lceil \text{END} \cdot f \rceil,
\]
for bounds in seconds, and $a \le i < b$ for bounds \texttt{af:bf}. The
frame numbers are those of the whole film, in the PNG names too: frame 60
is \texttt{frame\_000060.png} whichever part rendered it. Two parts that
share a bound, \texttt{0:2.5} and \texttt{2.5:5}, therefore hold every frame
of \texttt{0:5} exactly once, and joining them is copying their files into
one folder (or, for videos, ffmpeg's concat demuxer). Times are read as
fractions, so $\lceil 2.5 \cdot 30000/1001 \rceil$ is computed exactly and
the two parts agree on their shared bound.

@d Read a range of seconds or frames
@{_BOUND = re.compile(r"(?:(\d+)f|(\d+(?:\.\d*)?|\.\d+))?")


def parse_range(text):
    """(start, end) from 'START:END'; a bound is None (the film's start or end), an
    int (a frame number, written '60f') or a Fraction (seconds, written '2.5')."""
    first, colon, last = text.partition(":")
    bounds = []
    for bound in (first.strip(), last.strip()):
        found = _BOUND.fullmatch(bound)
        if not colon or found is None:
            raise PlayerError(f"--range: expected START:END in seconds (2.5:5) or "
                              f"frames (60f:120f), got {text!r}")
        frames, seconds = found.groups()
        bounds.append(int(frames) if frames is not None
                      else Fraction(seconds) if seconds is not None else None)
    return tuple(bounds)@| parse_range @}

Bounds past the end of the film are cut to it; a range that holds no frame
at all is an error, since rendering nothing is never what was meant.

@d Turn a range into the frame numbers it holds
@{def frame_span(bounds, fps, count):
    """The frame numbers of the film (`count` frames at `fps`) within `bounds`."""
    def number(bound, default):
        if bound is None:
            return default
        if isinstance(bound, int):
            return bound
        return math.ceil(bound * fps)
    first = min(number(bounds[0], 0), count)
    end = min(number(bounds[1], count), count)
    if first >= end:
        raise PlayerError(f"--range: holds no frame of the film "
                          f"(frames {first} to {end} of {count})")
    return range(first, end)@| frame_span @}

\section{Drawing a film}
\label{sec:film-renderer}

The domain gives the film as \texttt{Film(project)}: its \texttt{duration},
and \texttt{at(t)}, the clip that shows at time $t$ and its scene compiled
at the clip's local time (or \texttt{None} in a gap between clips, which the
player draws black). What the player adds is the GL side, and one rule:
nothing may be compiled once the film runs. A renderer built with
\texttt{constant\_parameters=True} compiles the values that do not move into
its program and keeps the animated ones (the slots of
\texttt{CompiledScene.live}) as uniforms, so that within a scene a new frame
only uploads a few numbers. Across scenes it would rebuild its program at
every scene change, and on llvmpipe that is a stall of tens to hundreds of
milliseconds, several frames' worth.

The choice is between a cache of programs in one renderer and one renderer
per scene; we take the second, because the renderer already is a cache of
one program, and a dictionary of renderers keyed by scene needs no new code
in the renderer. The \texttt{FilmRenderer} builds one for every scene that
has a clip on the time line, sets it to the scene at the clip's start
(which builds its program), and can then draw any frame by choosing the
renderer of the clip at $t$. (It asks the film for the scene in the middle
of each clip, not at its start: a clip's end is a sum of floats, and at a
start that equals the end of the clip before, rounded, the film may still
show the earlier clip.) Its \texttt{compile\_count} is the sum of its
renderers' counts; the tests check that it does not grow during playback.

@o qde/player/film.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""The film drawn by one renderer per scene, every program built before the first
frame."""

@<Import for the film renderer@>


class FilmRenderer:
    """Draws a project's film at any time in the current GL context. Every scene on
    the time line has a renderer of its own, built here, so no frame compiles."""

    def __init__(self, project):
        self.film = Film(project)
        self.duration = self.film.duration
        clips = project.timeline.clips
        self._middles = [clip.start + clip.duration / 2 for clip in clips]
        self._renderers = {}
        for middle in self._middles:
            clip, compiled = self.film.at(middle)
            if clip.scene not in self._renderers:
                self._renderers[clip.scene] = Renderer(constant_parameters=True)
            self._renderers[clip.scene].set_scene(compiled)

    @<Draw the film at a time into the bound framebuffer@>

    @<Render the film at a time into 8-bit pixels@>

    @<Run every scene's program once@>

    @<Count and free the renderers of the film@>@| FilmRenderer @}

Both ways of drawing look up the clip, hand the renderer the compiled scene
of the moment (which, for the same scene, is a change of uniforms only), and
pass the clip's local time as the shader's \texttt{render\_time}, as
\texttt{python -m qde.render --time} does.

@d Draw the film at a time into the bound framebuffer
@{def draw(self, time, width, height):
    """Draw the film at `time` (seconds) as width x height into the bound
    framebuffer; black in a gap between clips."""
    found = self.film.at(time)
    if found is None:
        GL.glClearColor(0.0, 0.0, 0.0, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        return
    clip, compiled = found
    renderer = self._renderers[clip.scene]
    renderer.set_scene(compiled)
    renderer.draw(width, height, time=clip.local_time(time))@}

The pixels of an exported frame are the renderer's colours rounded to
8 bits exactly as \texttt{Frame.save\_png} rounds them, so that a frame of
the player and a picture of \texttt{qde.render} agree to the bit.

@d Render the film at a time into 8-bit pixels
@{def pixels(self, time, width, height):
    """The film at `time` as 8-bit RGB, an array (height, width, 3), row 0 at
    the top; black in a gap between clips."""
    found = self.film.at(time)
    if found is None:
        return np.zeros((height, width, 3), np.uint8)
    clip, compiled = found
    renderer = self._renderers[clip.scene]
    renderer.set_scene(compiled)
    frame = renderer.render(width, height, time=clip.local_time(time))
    return np.clip(np.rint(frame.colour[..., :3] * 255.0), 0, 255).astype(np.uint8)@}

Building a program is not all of its cost: llvmpipe generates the machine
code of a shader at its first draw (Section~\ref{sec:programs}). The window
therefore draws a frame of every clip once, into its own
framebuffer, before its clock starts; \texttt{glFinish} makes sure the
driver really ran them.

@d Count and free the renderers of the film
@{@@property
def compile_count(self):
    """How many programs the renderers have built, together."""
    return sum(renderer.compile_count for renderer in self._renderers.values())

def delete(self):
    """Free the renderers' GL objects (in the context they were made in)."""
    for renderer in self._renderers.values():
        renderer.delete()
    self._renderers = {}@}

@d Run every scene's program once
@{def warm_up(self, width, height):
    """Draw a frame of every clip once, so that no shader is compiled by the
    driver during playback."""
    for middle in self._middles:
        self.draw(middle, width, height)
    GL.glFinish()@}

\section{Files that are complete or absent}
\label{sec:export-files}

An export can take hours, and it can end at any moment: the user presses
Ctrl+C, the machine is shut down, the disk fills up. A PNG written straight
to its final name would then exist half-written, look like a frame, and be
skipped by the next run. So every frame is written as every file of QDE is,
by \texttt{write\_file} (Section~\ref{sec:atomic-writes}): under a temporary
name in the same folder, flushed to the disk, and renamed when it is
complete; \texttt{os.replace} is atomic on POSIX file
systems~\cite{posix-rename}, so a frame's name either does not exist or
names the whole frame. The temporary name,
\texttt{.frame\_000060.png.\emph{pid}.\dots.tmp}, holds the number of the
process that writes it, so that one left by a killed export is removed by
the next write of the same frame. The video is written by ffmpeg itself, to
\texttt{FILE.mp4.partial}, and renamed when ffmpeg has finished it.

A rerun with the same settings then needs to render only the frames that are
not there. A frame counts as there when its file starts with the PNG
signature and an \texttt{IHDR} chunk of the requested size: the first 24
bytes of a PNG are the 8-byte signature, the chunk's length and type, and
its width and height as big-endian 32-bit integers~\cite{png-spec}. A frame
of another size is rendered again. The folder does not record the film or
the rate the frames were made from; changing those needs a new folder.

@d Write and recognise finished frames
@{PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def frame_path(folder, index):
    """The file of frame `index` in `folder`: frame_000060.png."""
    return Path(folder) / f"frame_{index:06d}.png"


def write_png(pixels, path):
    """Write 8-bit RGB pixels to `path` as a PNG, atomically."""
    encoded = io.BytesIO()
    Image.fromarray(pixels, "RGB").save(encoded, format="PNG")
    write_file(path, encoded.getvalue())


def has_frame(path, size):
    """Whether `path` is a finished PNG of `size` (width, height), by its header."""
    try:
        with open(path, "rb") as file:
            head = file.read(24)
    except OSError:
        return False
    return (len(head) == 24 and head[:8] == PNG_SIGNATURE and head[12:16] == b"IHDR"
            and struct.unpack(">II", head[16:24]) == tuple(size))@| frame_path write_png has_frame PNG_SIGNATURE @}

\subsection{The video through ffmpeg}

The video is encoded by ffmpeg~\cite{ffmpeg}, which reads raw RGB frames
on its standard input (\texttt{-f rawvideo -pix\_fmt rgb24}) at the exact
rate (\texttt{-r 30000/1001}) and writes H.264 with libx264 in the pixel
format \texttt{yuv420p}, the one that every player decodes; that format
halves the colour resolution in both directions, so the width and height
must be even. \texttt{+faststart} puts the index at the front of the file,
so that a browser can play it while it loads.

Which ffmpeg? QDE takes it from the wheel \texttt{imageio-ffmpeg} 0.8.2,
pinned in \texttt{requirements.txt}, which bundles a static build of
ffmpeg~9.0.2 for Linux, macOS and Windows, with libx264. The two have
different licences and a user should know both: the Python wrapper is
BSD-2-Clause, but the binary is built with \texttt{--enable-gpl
--enable-version3} (its \texttt{-L} says so), which makes it
GPL version~3 or later~\cite{imageio-ffmpeg}. QDE only runs it as a
separate program and links nothing of it, but whoever redistributes QDE
with the wheel redistributes a GPL binary and takes on the GPL's duties for
it. The alternative, the Debian package \texttt{ffmpeg}, has the same
licence, is not available on every machine QDE runs on, and would make
\texttt{make setup} install another 100 packages. A user who prefers their
own ffmpeg (one with a hardware encoder, or none of the GPL parts) names it
with \texttt{--ffmpeg PATH} or the environment variable
\texttt{QDE\_FFMPEG}; the wrapper's own variable
\texttt{IMAGEIO\_FFMPEG\_EXE} is honoured as well, after those two.

@d Find the ffmpeg to encode with
@{def find_ffmpeg(explicit=None):
    """The ffmpeg to run: `explicit` (--ffmpeg), else $QDE_FFMPEG, else the choice
    of imageio-ffmpeg ($IMAGEIO_FFMPEG_EXE, or the binary bundled with the wheel)."""
    chosen = explicit or os.environ.get("QDE_FFMPEG")
    if not chosen:
        try:
            import imageio_ffmpeg
            chosen = imageio_ffmpeg.get_ffmpeg_exe()
        except (ImportError, RuntimeError):
            raise PlayerError("no ffmpeg: install imageio-ffmpeg (requirements.txt), "
                              "or name one with --ffmpeg PATH or QDE_FFMPEG"
                              ) from None
    found = shutil.which(chosen)
    if found is None:
        raise PlayerError(f"ffmpeg {chosen!r}: no such program")
    return found@| find_ffmpeg @}

ffmpeg runs in a session of its own, so that the Ctrl+C of the terminal
reaches the player only and the player decides what happens to the
encoder. Its messages go to a temporary file, and the last of them becomes
the one line the player reports when ffmpeg fails.

@o qde/player/video.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""H.264 video written by ffmpeg from raw RGB frames."""

@<Import for the video module@>


@<Find the ffmpeg to encode with@>


class VideoWriter:
    """An H.264 (yuv420p) MP4 at `path`, fed frame by frame; it is FILE.partial
    until finish() renames it, and abort() removes it."""

    def __init__(self, path, size, fps, ffmpeg):
        self.path = Path(path)
        self.partial = self.path.with_name(self.path.name + ".partial")
        width, height = size
        command = [ffmpeg, "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{width}x{height}",
                   "-r", f"{fps.numerator}/{fps.denominator}", "-i", "pipe:0",
                   "-c:v", "libx264", "-pix_fmt", "yuv420p",
                   "-movflags", "+faststart", "-f", "mp4", str(self.partial)]
        self._messages = tempfile.TemporaryFile()
        try:
            self._process = subprocess.Popen(
                command, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                stderr=self._messages, start_new_session=True)
        except OSError as error:
            raise PlayerError(f"ffmpeg {ffmpeg}: cannot be started: "
                              f"{error.strerror}") from None

    @<Feed a frame to ffmpeg and finish or abandon the video@>@| VideoWriter @}

@d Feed a frame to ffmpeg and finish or abandon the video
@{def write(self, pixels):
    """Append one frame: 8-bit RGB pixels (height, width, 3)."""
    try:
        self._process.stdin.write(np.ascontiguousarray(pixels).data)
    except (BrokenPipeError, OSError):
        raise self._failure() from None

def finish(self):
    """Wait for ffmpeg to end the file, then give it its name."""
    try:
        self._process.stdin.close()
    except OSError:
        pass
    if self._process.wait() != 0:
        raise self._failure()
    os.replace(self.partial, self.path)

def abort(self):
    """Stop ffmpeg and remove what it wrote."""
    self._process.kill()
    self._process.wait()
    self.partial.unlink(missing_ok=True)

def _failure(self):
    self.abort()
    self._messages.seek(0)
    lines = self._messages.read().decode(errors="replace").strip().splitlines()
    said = lines[-1] if lines else f"exit status {self._process.returncode}"
    return PlayerError(f"ffmpeg failed: {said}")@}

\section{Rendering with several processes}
\label{sec:export-jobs}

Rendering on llvmpipe is CPU work, and a machine with $n$ cores could
render $n$ frames at once. Threads cannot do it for us: an OpenGL context
is current in one thread at a time, the Python code between the draws
(binding the scene, converting and compressing the pixels) holds the global
interpreter lock, and llvmpipe already spreads each single draw over its
own worker threads, so that more threads in one process mostly wait for
each other. Processes have none of those limits: each opens its own EGL
context, builds its own programs and renders its share of the frames.
\texttt{--jobs N} starts $N$ of them with \texttt{multiprocessing} in the
\emph{spawn} mode~\cite{python-multiprocessing}, which starts each worker as
a fresh interpreter; the default \emph{fork} mode would copy the parent's
state, and an EGL or GL state copied into a child is undefined behaviour.

Because frame $i$ depends only on $i$, the work splits without planning:
the pool hands the missing frame numbers out one at a time, and
\texttt{imap} gives the results back in frame order, which is the order the
video needs. Each worker writes its PNGs itself; for a video it sends the
pixels back to the parent, the only process that talks to ffmpeg. Workers
ignore SIGINT, so that Ctrl+C, which the terminal sends to every process of
the group, is handled once, by the parent. A worker that cannot open its
context or read the project keeps the error and raises it with its first
frame; raising it while the pool starts the worker would make the pool start
it again, forever. Errors go back to the parent as \texttt{PlayerError}s
carrying their message, because the pool must pickle them and not every
exception can be pickled.

@d Render frames in a worker of its own
@{_maker = None


def _start_worker(job):
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    global _maker
    try:
        _maker = FrameMaker(job)
    except Exception as error:  # raised again with the first frame
        _maker = error


def _make_in_worker(index):
    if isinstance(_maker, Exception):
        raise PlayerError(str(_maker))
    try:
        return _maker.make(index)
    except Exception as error:  # as one line: not every exception can be pickled
        raise PlayerError(f"frame {index}: {error}") from None@}

A \texttt{FrameMaker} is what each process holds: the context, the film
renderer and the settings. It renders one frame, writes its PNG when the
export makes frames, and returns the pixels when it makes a video.

@d Render one frame and write it where it goes
@{class FrameMaker:
    """Renders frames of an export in this process (its own headless context)."""

    def __init__(self, job):
        self.job = job
        headless_context()
        self.film = FilmRenderer(load_project(job.project))

    def make(self, index):
        """Render frame `index`; write its PNG when the job makes frames, and
        return its pixels when it makes a video."""
        width, height = self.job.size
        pixels = self.film.pixels(frame_time(index, self.job.fps), width, height)
        if self.job.frames is not None:
            write_png(pixels, frame_path(self.job.frames, index))
        return pixels if self.job.video is not None else None@| FrameMaker @}

\section{The export}
\label{sec:export}

An \texttt{ExportJob} holds the settings of one export; \texttt{export}
checks them, renders the frames that are missing and writes the video. The
checks come first and render nothing, so that a bad setting costs no time
and leaves no file: the project must load, the range must hold frames, the
frame folder must be writable, and for a video the size must be even, the
video's folder writable, and ffmpeg found.

@o qde/player/export.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""Headless export of a film: a PNG sequence, an H.264 video, or both."""

@<Import for the export module@>


@<Hold the settings of an export@>


@<Write and recognise finished frames@>


@<Render one frame and write it where it goes@>


@<Render frames in a worker of its own@>


@<Export the frames of a job@>


@<Say what an interrupted export keeps@>


@<Check a job before rendering anything@>


@<Hand out the missing frames to this process or a pool@>


@<Show the progress of an export@>@}

The settings are those of the command line, parsed; a rate of
\texttt{None} is the time line's own.

@d Hold the settings of an export
@{@@dataclasses.dataclass(frozen=True)
class ExportJob:
    """The settings of one export. `bounds` is a parsed --range."""

    project: Path
    size: tuple = (640, 360)
    fps: Fraction = None
    frames: Path = None
    video: Path = None
    bounds: tuple = (None, None)
    jobs: int = 1
    ffmpeg: str = None@| ExportJob @}

With the checks done, the frames are visited in order. A frame that is
there already is skipped (and read back only when a video needs its
pixels); a missing one comes from the renderer. The video is fed in frame
order and named at the end.

@d Export the frames of a job
@{def export(job, stream=None):
    """Render the frames of `job` that are missing and write its video; returns
    how many frames were rendered. Raises PlayerError, or Interrupted on Ctrl+C."""
    job, span = _checked(job)
    missing = [i for i in span if job.frames is None
               or not has_frame(frame_path(job.frames, i), job.size)]
    progress = Progress(len(span), stream or sys.stderr)
    pool, writer, wanted = None, None, set(missing)
    try:
        pool, rendered = _renderings(job, missing)
        if job.video is not None:
            ffmpeg = find_ffmpeg(job.ffmpeg)
            writer = VideoWriter(job.video, job.size, job.fps, ffmpeg)
        for index in span:
            pixels = next(rendered) if index in wanted else None
            if writer is not None:
                if pixels is None:
                    pixels = np.asarray(Image.open(frame_path(job.frames, index)))
                writer.write(pixels)
            progress.step(index in wanted)
        if writer is not None:
            writer.finish()
        progress.end()
        return len(missing)
    @<Clean up after an export that did not finish@>@}

Whatever stops the export early, the pool is stopped, the unfinished video
removed, and the temporary files of the frames that were still being
written are deleted (their writers have ended with the pool); finished
frames stay. Ctrl+C becomes
\texttt{Interrupted}, which the command reports in one line with exit
status 130, the shell's code for a program ended by SIGINT ($128 + 2$).

@d Clean up after an export that did not finish
@{except BaseException as error:
    progress.end()
    if pool is not None:
        pool.terminate()
        pool.join()
    if writer is not None:
        writer.abort()
    if job.frames is not None:
        for index in missing:
            for partial in Path(job.frames).glob(f".frame_{index:06d}.png.*.tmp"):
                partial.unlink(missing_ok=True)
    if isinstance(error, KeyboardInterrupt):
        raise Interrupted(_what_is_kept(job, span)) from None
    if isinstance(error, Exception) and not isinstance(error, PlayerError):
        raise PlayerError(str(error) or type(error).__name__) from None
    raise
finally:
    if pool is not None:
        pool.close()@}

The one line of an interruption says what is kept, so that the user knows
whether running the same command again has anything to resume.

@d Say what an interrupted export keeps
@{def _what_is_kept(job, span):
    if job.frames is None:
        return "interrupted; the video was not written"
    kept = sum(has_frame(frame_path(job.frames, index), job.size) for index in span)
    return f"interrupted; {kept} of {len(span)} frames are in {job.frames}"@}

The checks fill in the defaults (the rate of the time line) and return the
frame numbers the job covers. The writability of a folder is checked by
creating a file in it, which is the only test that answers for every kind
of file system and permission.

@d Check a job before rendering anything
@{def _checked(job):
    try:
        project = load_project(job.project)
    except (OSError, ValueError) as error:
        raise PlayerError(str(error)) from None
    fps = job.fps if job.fps is not None else parse_fps(repr(project.timeline.fps))
    job = dataclasses.replace(job, fps=fps, jobs=max(1, job.jobs))
    count = frame_count(project.timeline.length, fps)
    if count == 0:
        raise PlayerError(f"{job.project}: the time line is empty; nothing to export")
    span = frame_span(job.bounds, fps, count)
    if job.frames is not None:
        _check_writable(job.frames, create=True)
    if job.video is not None:
        if job.size[0] % 2 or job.size[1] % 2:
            raise PlayerError(f"--video: H.264 in yuv420p needs an even width and "
                              f"height, got {job.size[0]}x{job.size[1]}")
        _check_writable(job.video.parent, create=False)
        find_ffmpeg(job.ffmpeg)
    return job, span


def _check_writable(folder, create):
    try:
        if create:
            folder.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=folder).close()
    except OSError as error:
        raise PlayerError(f"{folder}: cannot write here ({error.strerror})") from None@}

One job, or a single missing frame, renders in this process, which spares
the start of a worker; otherwise a pool of spawned workers renders. Either
way the caller gets an iterator of results in frame order.

@d Hand out the missing frames to this process or a pool
@{def _renderings(job, missing):
    """(pool or None, an iterator of the missing frames' results in order)."""
    if not missing:
        return None, iter(())
    if job.jobs == 1 or len(missing) == 1:
        maker = FrameMaker(job)
        return None, (maker.make(index) for index in missing)
    context = multiprocessing.get_context("spawn")
    pool = context.Pool(min(job.jobs, len(missing)), _start_worker, (job,))
    return pool, pool.imap(_make_in_worker, missing, chunksize=1)@}

\subsection{Progress}

A long export says how far it is: the frames done of the frames in the
range, the rate of rendering, and the time that is left at that rate. On a
terminal the line is redrawn in place; when the standard error is a file
or a pipe (a log, a test) it is written as a new line at most once a second
and once at the end, so that a log stays short and a program can read the
last line. Skipped frames count as done but not in the rate.

@d Show the progress of an export
@{class Progress:
    """frames done, frames per second, time left; on one line of a terminal."""

    def __init__(self, total, stream):
        self.total, self.stream, self.done, self.rendered = total, stream, 0, 0
        self.start = self.shown = time.monotonic()
        self.terminal = stream.isatty()
        self._open = False

    def step(self, rendered):
        """Count a frame, rendered now or found finished."""
        self.done += 1
        self.rendered += bool(rendered)
        now = time.monotonic()
        if self.terminal or now - self.shown >= 1.0 or self.done == self.total:
            self.shown = now
            self._show(now)

    def _show(self, now):
        rate = self.rendered / max(now - self.start, 1e-9)
        left = (self.total - self.done) / rate if rate > 0 else 0.0
        filled = round(20 * self.done / self.total)
        line = (f"qde.player: [{'#' * filled}{'.' * (20 - filled)}] {self.done}/"
                f"{self.total} frames, {rate:.1f} fps, {left:.0f} s left")
        self.stream.write(f"\r{line}\033[K" if self.terminal else line + "\n")
        self.stream.flush()
        self._open = self.terminal

    def end(self):
        """End the line on a terminal."""
        if self._open:
            self.stream.write("\n")
            self._open = False@| Progress @}

\section{The player's window}
\label{sec:player-window}

The window plays the film in real time. Real time means that the frame on
screen is always the one due by the clock: when a frame takes longer to
render than $1/f$, the next one shown is the one due by then, and the frames
in between are dropped; the film is never slowed down to show every frame.
The clock is \texttt{time.monotonic}, which no change of the system's clock
moves. Playing from frame $i_0$, started at clock time $c_0$, the frame due at
clock time $c$ is
\[
  i(c) = i_0 + \lfloor (c - c_0) \cdot f \rfloor ,
\]
the same arithmetic as the export, so the window shows exactly the export's
frames, just not all of them. After a frame is shown the window waits until
the next frame is due (no waiting when it is late already). Pausing,
seeking and looping only set a new $i_0$ and $c_0$.

Everything is compiled before the clock starts: the \texttt{FilmRenderer}
builds a program for every scene when the GL context is made, and the
first paint runs each program once before it shows a frame
(Section~\ref{sec:film-renderer}). The window records the clock time of every
frame it shows and every frame it drops, which is what the tests and the
benchmark measure.

@o qde/player/window.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""The player's window: a film in real time, frames dropped rather than slowed."""

@<Import for the player window@>

SEEK_SECONDS = 1.0


class PlayerWindow(QOpenGLWidget):
    """Plays a project's film at `fps` from `start` seconds; Space pauses, the arrow
    keys seek by SEEK_SECONDS, Esc closes."""

    closed = Signal()

    def __init__(self, project, fps, start=0.0, loop=False, stats=False):
        super().__init__()
        @<Set the player window at the start of the film@>
        @<Make the timer and the overlay of the player window@>

    @<Build the film renderer when the window's context exists@>

    @<Paint the frame that is due@>

    @<Show the first picture before the clock starts@>

    @<Show the frame rate over the picture@>

    @<Find the frame that is due by the clock@>

    @<Answer the player's keys@>


@<Play a film in a window until it is closed@>
@| PlayerWindow SEEK_SECONDS @}

The window starts at frame $\lfloor T f \rfloor$ of \texttt{--start T}, and
keeps, besides its clock's base, what the tests and the benchmark read: the
frames it showed, with their clock times, and the frames it dropped.

@d Set the player window at the start of the film
@{self.project, self.fps, self.loop = project, fps, loop
self.count = frame_count(project.timeline.length, fps)
self.films, self.error = None, None
self.shown = []        # (clock time, frame number) of every frame drawn
self.dropped = 0
self.compiles_before_playing = None
self.paused, self._counting, self._clock_started = False, False, False
self.index = min(max(math.floor(Fraction(start) * fps), 0), self.count - 1)
self._base = (self.index, None)   # (frame i0, clock time c0)@}

The timer that wakes the window for the next frame is Qt's precise kind,
which keeps to the millisecond; the coarse default may be 5\,\% late. The
overlay of \texttt{--stats} is a label on top of the picture, so that it
costs no GL.

@d Make the timer and the overlay of the player window
@{self._next = QtCore.QTimer(self)
self._next.setSingleShot(True)
self._next.setTimerType(Qt.TimerType.PreciseTimer)
self._next.timeout.connect(self.update)
self._stats = None
if stats:
    self._stats = QtWidgets.QLabel(self)
    self._stats.setStyleSheet("color: white; background: rgba(0, 0, 0, 128);"
                              "padding: 2px 6px; font-family: monospace;")
    self._stats.move(6, 6)
self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
self.setWindowTitle(f"QDE player ({self.count} frames at {float(fps):g} fps)")@}

@d Build the film renderer when the window's context exists
@{def initializeGL(self):
    try:
        self.films = FilmRenderer(self.project)
    except Exception as error:  # reported by play() once the window has closed
        self.error = str(error) or type(error).__name__
        QtCore.QTimer.singleShot(0, self.close)
        return
    self.context().aboutToBeDestroyed.connect(self._release)

def _release(self):
    if self.films is not None:
        self.makeCurrent()
        self.films.delete()
        self.doneCurrent()
        self.films = None

def closeEvent(self, event):
    self._next.stop()
    self._release()
    super().closeEvent(event)
    self.closed.emit()@}

The first paint warms the programs up and draws the first frame, but does
not start the clock: the first frame that Qt puts on the screen costs more
than the others (Qt builds the program that copies the widget's picture
into the window, and llvmpipe translates it), and that cost belongs to the
start, not to the film. The clock starts when that first frame has been
swapped to the screen. Every paint after it draws the frame that is due,
counts the ones skipped since the last one, and sets the timer for the
next.

@d Paint the frame that is due
@{def paintGL(self):
    if self.films is None:
        return
    ratio = self.devicePixelRatioF()
    width = max(1, round(self.width() * ratio))
    height = max(1, round(self.height() * ratio))
    if not self._clock_started:
        self._show_first_picture(width, height)
        return
    index = self.due_frame()
    if self._counting and index > self.index + 1:
        self.dropped += index - self.index - 1
    self.index, self._counting = index, not self.paused
    self.films.draw(frame_time(index, self.fps), width, height)
    now = time.monotonic()
    self.shown.append((now, index))
    if self._stats is not None:
        self._show_stats(now, index)
    if not self.paused:
        first, started = self._base
        due = started + (index + 1 - first) / self.fps
        self._next.start(max(0, math.ceil((due - now) * 1000)))@}

Until the clock starts, a paint shows the first frame; the first paint of
all also runs every program once.

@d Show the first picture before the clock starts
@{def _show_first_picture(self, width, height):
    if self.compiles_before_playing is None:
        self.films.warm_up(width, height)
        self.compiles_before_playing = self.films.compile_count
        self.frameSwapped.connect(self._start_clock)
    self.films.draw(frame_time(self.index, self.fps), width, height)

def _start_clock(self):
    self.frameSwapped.disconnect(self._start_clock)
    self._clock_started = True
    self.update()@}

The overlay shows the rate of the last second of frames, the frames dropped
so far and the film time.

@d Show the frame rate over the picture
@{def _show_stats(self, now, index):
    recent = [when for when, _ in self.shown[-240:] if now - when <= 1.0]
    span = recent[-1] - recent[0]
    rate = (len(recent) - 1) / span if span > 0 else 0.0
    self._stats.setText(f"{rate:5.1f} fps  {self.dropped} dropped  "
                        f"{frame_time(index, self.fps):6.2f} s")
    self._stats.adjustSize()@}

The base $(i_0, c_0)$ is set when the clock starts (the first frame due);
at the end of the film the window either starts again from frame~0 or
stops on the last frame, paused.

@d Find the frame that is due by the clock
@{def due_frame(self):
    """The frame number that the clock says is due now."""
    first, started = self._base
    now = time.monotonic()
    if started is None or self.paused:
        self._base = (first, now)
        return first
    index = first + math.floor((now - started) * self.fps)
    if index < self.count:
        return index
    if self.loop:
        self._base = (0, started + Fraction(self.count - first) / self.fps)
        return self.due_frame()
    self._base, self.paused = (self.count - 1, now), True
    return self.count - 1

@@property
def time(self):
    """The film time of the frame shown last (seconds)."""
    return frame_time(self.index, self.fps)

def seek(self, seconds):
    """Show the frame at `seconds` (within the film) and go on from there."""
    self.seek_frame(math.floor(Fraction(seconds) * self.fps))

def seek_frame(self, index):
    """Show frame `index` (kept within the film) and go on from there."""
    index = min(max(index, 0), self.count - 1)
    self._base, self.index, self._counting = (index, time.monotonic()), index, False
    self.update()@}

Space pauses and plays on (at the end of the film it plays again from the
start), the arrow keys seek one second back and forth (in frames, so that
a seek from frame $i$ lands on $i \pm f$, whatever the rounding of the
times), Home goes to the
start, and Esc closes the window, which ends the player with exit status 0.

@d Answer the player's keys
@{def toggle_pause(self):
    """Pause, or play on from the frame shown (from the start at the end)."""
    index = self.index
    if self.paused and index >= self.count - 1:
        index = 0
    self.paused = not self.paused
    self._base, self.index, self._counting = (index, time.monotonic()), index, False
    self.update()

def keyPressEvent(self, event):
    key = event.key()
    if key == Qt.Key.Key_Space:
        self.toggle_pause()
    elif key in (Qt.Key.Key_Left, Qt.Key.Key_Right):
        sign = -1 if key == Qt.Key.Key_Left else 1
        self.seek_frame(self.index + sign * round(SEEK_SECONDS * self.fps))
    elif key == Qt.Key.Key_Home:
        self.seek_frame(0)
    elif key == Qt.Key.Key_Escape:
        self.close()
    else:
        super().keyPressEvent(event)@}

\texttt{play} opens the window on a project and returns when it is
closed. It runs a local event loop that ends with the window, rather than
the application's loop, so that it can run inside a program (or a test)
that has other windows. A full-screen window is also given the screen's
size: without a window manager (on a bare X server) asking for full screen
alone leaves the window as small as it was.

@d Play a film in a window until it is closed
@{def play(project, fps, size=(640, 360), start=0.0, loop=False, fullscreen=False,
         stats=False):
    """Show the film of `project` in a window until it is closed; returns 0."""
    use_gl33_core()
    application = QtWidgets.QApplication.instance() or QtWidgets.QApplication(
        sys.argv[:1])
    window = PlayerWindow(project, fps, start, loop, stats)
    ending = QtCore.QEventLoop()
    window.closed.connect(ending.quit)
    if fullscreen:
        window.setGeometry(application.primaryScreen().geometry())
        window.showFullScreen()
    else:
        window.resize(*size)
        window.show()
    ending.exec()
    application.processEvents()
    if window.error is not None:
        raise PlayerError(window.error)
    return 0@}

\section{The command}
\label{sec:player-command}

The command reads its arguments, and with \texttt{--frames} or
\texttt{--video} exports; otherwise it opens the window. The export module
is imported only for an export and the window module only for a window,
which is how the export stays free of Qt. Every error ends the command with
one line on the standard error that starts with \texttt{qde.player:}; the
argument parser's own two-line messages are replaced by such a line too.

@o qde/player/__main__.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""python -m qde.player PROJECT.json: play a film, or export it as frames or video."""

@<Import for the player command@>


@<Parse the player's arguments@>


def main(argv=None):
    """Play a film in a window, or export it as PNG frames or an H.264 video."""
    try:
        arguments = _parser().parse_args(argv)
        if arguments.frames is not None or arguments.video is not None:
            return _export(arguments)
        return _play(arguments)
    except Interrupted as error:
        print(f"qde.player: {error}", file=sys.stderr)
        return 130
    except PlayerError as error:
        print(f"qde.player: {error}", file=sys.stderr)
        return 2 if isinstance(error, ArgumentError) else 1


@<Export or play as the arguments say@>


if __name__ == "__main__":
    sys.exit(main())@}

@d Parse the player's arguments
@{class ArgumentError(PlayerError):
    """The command line is wrong."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise ArgumentError(message)


def _option(parse):
    def read(text):
        try:
            return parse(text)
        except PlayerError as error:  # argparse names the option itself
            raise argparse.ArgumentTypeError(str(error).split(": ", 1)[-1]) from None
    read.__name__ = parse.__name__
    return read


def _parser():
    parser = _Parser(prog="python -m qde.player", description=main.__doc__)
    parser.add_argument("project", type=Path, help="the project file (JSON)")
    parser.add_argument("--size", type=_option(parse_size), default=(640, 360),
                        help="WIDTHxHEIGHT (default 640x360)")
    parser.add_argument("--fps", type=_option(parse_fps),
                        help="frames per second, e.g. 30000/1001 (default: the "
                             "time line's)")
    @<Add the window's options@>
    @<Add the options of an export@>
    return parser@}

@d Add the window's options
@{parser.add_argument("--start", type=float, default=0.0, metavar="T",
                    help="window: start at T seconds")
parser.add_argument("--loop", action="store_true",
                    help="window: play again at the end")
parser.add_argument("--fullscreen", action="store_true",
                    help="window: fill the screen")
parser.add_argument("--stats", action="store_true", help="window: show fps and drops")@}

@d Add the options of an export
@{parser.add_argument("--frames", type=Path, metavar="DIR",
                    help="export: write frame_000000.png ... into DIR")
parser.add_argument("--video", type=Path, metavar="FILE.mp4",
                    help="export: write an H.264 video")
parser.add_argument("--range", type=_option(parse_range), default=(None, None),
                    metavar="START:END",
                    help="export: seconds (2.5:5) or frames (60f:120f), half-open")
parser.add_argument("--jobs", type=int, default=1, metavar="N",
                    help="export: render with N processes")
parser.add_argument("--ffmpeg", metavar="PATH",
                    help="export: the ffmpeg to encode with (or set QDE_FFMPEG)")@}

The window's options mean nothing to an export, and the reverse; mixing
them is refused rather than silently ignored. The window needs a display;
without one the command says so and points to the export.

@d Export or play as the arguments say
@{def _export(arguments):
    for option in ("loop", "fullscreen", "stats"):
        if getattr(arguments, option):
            raise ArgumentError(f"--{option} is for the window; an export has none")
    if arguments.jobs < 1:
        raise ArgumentError(f"--jobs: expected at least 1, got {arguments.jobs}")
    from qde.player.export import ExportJob, export
    export(ExportJob(arguments.project, arguments.size, arguments.fps,
                     arguments.frames, arguments.video, arguments.range,
                     arguments.jobs, arguments.ffmpeg))
    return 0


def _play(arguments):
    if arguments.range != (None, None) or arguments.jobs != 1 or arguments.ffmpeg:
        raise ArgumentError("--range, --jobs and --ffmpeg are for an export "
                            "(--frames DIR or --video FILE.mp4)")
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise PlayerError("no display (DISPLAY and WAYLAND_DISPLAY are unset); "
                          "export with --frames DIR or --video FILE.mp4 instead")
    from qde.player.window import play
    try:
        project = load_project(arguments.project)
    except (OSError, ValueError) as error:
        raise PlayerError(str(error)) from None
    fps = arguments.fps or parse_fps(repr(project.timeline.fps))
    if frame_count(project.timeline.length, fps) == 0:
        raise PlayerError(f"{arguments.project}: the time line is empty; "
                          "nothing to play")
    return play(project, fps, arguments.size, arguments.start, arguments.loop,
                arguments.fullscreen, arguments.stats)@}

\section{Installing QDE}
\label{sec:packaging}

A user who is given QDE as a package wants commands, not
\texttt{python -m}. Tangling therefore writes a file
\texttt{pyproject.toml} into \texttt{build/}, next to the package, so that

\begin{verbatim}
pip install build/
\end{verbatim}

installs QDE with three commands: \texttt{qde} (the editor),
\texttt{qde-player} and \texttt{qde-render}. Each is the \texttt{main}
function of the module that \texttt{python -m} runs, and each returns the
exit status, which the script that pip writes passes to
\texttt{sys.exit}~\cite{pypa-entry-points}. The node definitions, the bundled
projects and the tracer's GLSL are data files of the package and must be
installed with it.

@o pyproject.toml
@{# Tangled from chapters/player.w: edit the chapter, not this file.
[build-system]
requires = ["setuptools>=61"]
build-backend = "setuptools.build_meta"

[project]
name = "qde"
version = "0.1.0"
description = "QDE: signed distance scenes, edited as node graphs, sphere traced"
requires-python = ">=3.10"
dependencies = ["numpy", "PyOpenGL", "Pillow", "PyQt5", "imageio-ffmpeg"]

[project.scripts]
qde = "qde.editor.__main__:main"
qde-player = "qde.player.__main__:main"
qde-render = "qde.render.__main__:main"

[tool.setuptools.packages.find]
include = ["qde", "qde.*"]

[tool.setuptools.package-data]
"*" = ["*.json", "*.glsl"]@}


\section{A contact sheet}
\label{sec:contact-sheet}

Figure~\ref{fig:contact} shows what the export makes of the demo film:
twelve frames at $320\times180$, equally spaced in time, tiled by Pillow
with the time of each frame and the scene it shows below it. \texttt{make pdf} makes the figure
with the export itself: at the rate $f = 12/d$ for a film of $d$ seconds the
film has exactly $\operatorname{round}(d \cdot 12/d) = 12$ frames, at
$t_i = i\,d/12$.

\begin{figure}[htbp]
\centering
\IfFileExists{figures/contact.png}{%
\includegraphics[width=\textwidth]{figures/contact.png}}{\fbox{contact sheet
missing: make pdf}}
\caption{Twelve frames of the demo film, exported by
\texttt{python -m qde.player --frames} at $320\times180$ and tiled by
\texttt{python -m qde.player.contact}.}
\label{fig:contact}
\end{figure}

@o qde/player/contact.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""python -m qde.player.contact OUTPUT.png: twelve exported frames of the demo film,
tiled four by three with their times."""

@<Import for the contact sheet@>

DEMO = Path(qde.__file__).parent / "projects" / "demo.json"
COLUMNS, ROWS, SIZE, LABEL, GAP = 4, 3, (320, 180), 30, 6


def main(argv=None):
    """Export twelve frames of the demo film and tile them into OUTPUT.png."""
    output = Path((argv if argv is not None else sys.argv[1:])[0])
    timeline = load_project(DEMO).timeline
    fps = COLUMNS * ROWS / Fraction(timeline.length)
    with tempfile.TemporaryDirectory() as folder:
        export(ExportJob(DEMO, SIZE, fps, frames=Path(folder)))
        sheet = _tiled(Path(folder), timeline, fps)
    output.parent.mkdir(parents=True, exist_ok=True)
    encoded = io.BytesIO()
    sheet.save(encoded, format="PNG")
    write_file(output, encoded.getvalue())
    return 0


@<Tile the frames with their times and scenes@>


if __name__ == "__main__":
    sys.exit(main())@}

Each tile is labelled with the time of its frame and the scene the time line
shows then.

@d Tile the frames with their times and scenes
@{def _tiled(folder, timeline, fps):
    width, height = SIZE[0] + GAP, SIZE[1] + LABEL
    sheet = Image.new("RGB", (COLUMNS * width - GAP, ROWS * height), "white")
    writing, font = ImageDraw.Draw(sheet), ImageFont.load_default(size=21)
    for index in range(COLUMNS * ROWS):
        x, y = index % COLUMNS * width, index // COLUMNS * height
        sheet.paste(Image.open(frame_path(folder, index)), (x, y))
        t = frame_time(index, fps)
        clip = timeline.clip_at(t)
        scene = clip.scene.name if clip is not None else "(gap)"
        writing.text((x + 4, y + SIZE[1] + 3), f"{t:.2f} s   {scene}",
                     fill="black", font=font)
    return sheet@}

\section{Measured}
\label{sec:player-speed}
\input{bench/player_numbers.tex}

\texttt{python -m qde.player.benchmark} (part of \texttt{make bench}, and
of \texttt{make pdf} when its table is missing) measures the player on the
demo film on \playerMachine. Playback runs the window at
\playerPlaySize{} for \playerPlaySeconds\,s of the film (or to its end, if it
is shorter) under the virtual X server, at the film's \playerFilmFps{} frames per second; a frame's rate is
one over the time since the frame before it. The export renders
\playerExportFrames{} frames of the film at \playerExportSize{} to PNG with
one and with two processes, twice each, in turns, and the better run of
each counts; its throughput is the number of frames over the time from the
first finished frame to the last (the file times tell), so that the start
of the processes is not in it, and the start is measured on
its own, from starting the command to the first frame on disk, and from
opening the project to the first frame in the window.

\begin{center}
\begin{tabular}{lr}
\toprule
measure & value \\
\midrule
playback, median & \playerAt{play_fps_median} fps \\
playback, 5th percentile & \playerAt{play_fps_p5} fps \\
playback, frames dropped & \playerAt{play_dropped} of \playerAt{play_due} \\
export, 1 job & \playerAt{export_fps_1} fps \\
export, 2 jobs & \playerAt{export_fps_2} fps \\
window: project opened to first frame & \playerAt{window_first_frame_s} s \\
export: command started to first frame & \playerAt{export_first_frame_s} s \\
\bottomrule
\end{tabular}
\end{center}

On llvmpipe every frame is traced on the CPU, so the window cannot keep up
with the film's rate at \playerPlaySize{}: it shows what it can and drops
the rest, exactly as intended, and the film keeps its length. Two export
processes rendered \playerAt{export_gain_2} times as many frames per second
as one. llvmpipe already spreads one draw over as many threads as the
machine has cores, so a second process can only win the time that those
threads leave a core idle: while one process converts, compresses and
writes a PNG, and where the threads of one draw wait for each other. On two
cores that is little; \texttt{--jobs} pays on machines with more cores than
llvmpipe keeps busy, and most of all across machines, with
\texttt{--range}. On a shared machine these numbers also vary from run to
run by tens of percent with the other work on it.

@o qde/player/benchmark.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""How fast the player plays and exports the demo film (build/bench/player.csv and
player_numbers.tex)."""

@<Import for the player benchmark@>

DEMO = Path(qde.__file__).parent / "projects" / "demo.json"
OUTPUT = Path(qde.__file__).resolve().parent.parent / "bench" / "player.csv"
PLAY_SIZE, PLAY_SECONDS, EXPORT_SIZE, EXPORT_FRAMES = (640, 360), 20.0, (640, 360), 36


@<Measure the player and write what was measured@>


@<Time an export of the demo film@>


@<Time the window playing the demo film@>


@<Write the player's table and numbers@>


if __name__ == "__main__":
    main()@}

The exports run first, each in a process of its own, and the window last,
under a virtual X server when there is no display.

@d Measure the player and write what was measured
@{def main():
    """Measure playback and export of the demo film; write the table and the
    numbers for the text."""
    runs = [(jobs, _export(jobs)[0]) for _ in range(2) for jobs in (1, 2)]
    numbers = {f"export_fps_{jobs}": max(rate for j, rate in runs if j == jobs)
               for jobs in (1, 2)}
    gain = numbers["export_fps_2"] / numbers["export_fps_1"]
    numbers["export_gain_2"] = round(gain, 2)
    numbers["export_first_frame_s"] = _export(1, frames=1)[1]
    server = None
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        server = VirtualDisplay()
    try:
        playback, renderer = _playback()
    finally:
        if server is not None:
            server.stop()
    numbers.update(playback)
    machine = f"{processor()}, {os.cpu_count()} cores, {renderer}"
    _write(numbers, machine)
    print(f"machine: {machine}")
    for name, value in numbers.items():
        print(f"{name:>24}: {value}")@}

An export is timed as a user would run it, as a command in a process of its
own; the finished frames' modification times say when each was done.

@d Time an export of the demo film
@{def _export(jobs, frames=EXPORT_FRAMES):
    """(frames per second from first to last frame, seconds to the first frame)."""
    with tempfile.TemporaryDirectory() as folder:
        size = f"{EXPORT_SIZE[0]}x{EXPORT_SIZE[1]}"
        package = str(Path(qde.__file__).parent.parent)
        path = os.pathsep.join(filter(None, (package, os.environ.get("PYTHONPATH"))))
        started = time.time()
        command = [sys.executable, "-m", "qde.player", str(DEMO), "--frames", folder,
                   "--size", size, "--range", f"0f:{frames}f", "--jobs", str(jobs)]
        run = subprocess.run(command, env=dict(os.environ, PYTHONPATH=path),
                             stderr=subprocess.PIPE, text=True)
        if run.returncode != 0:
            raise SystemExit(f"qde.player.benchmark: {run.stderr.strip()}")
        done = sorted(path.stat().st_mtime for path in Path(folder).glob("*.png"))
    rate = (len(done) - 1) / (done[-1] - done[0]) if len(done) > 1 else 0.0
    return round(rate, 2), round(done[0] - started, 2)@}

Playback is timed in this process, in the real window: it plays the film
from its start for \texttt{PLAY\_SECONDS}, and the window's own record of
the frames it showed and dropped gives the numbers.

@d Time the window playing the demo film
@{def _playback():
    use_gl33_core()
    application = QtWidgets.QApplication.instance() or QtWidgets.QApplication([])
    opened = time.monotonic()
    project = load_project(DEMO)
    window = PlayerWindow(project, parse_fps(repr(project.timeline.fps)))
    window.resize(*PLAY_SIZE)
    window.show()
    while not window.shown or window.shown[-1][0] - window.shown[0][0] < PLAY_SECONDS:
        if window.paused:
            break
        application.processEvents(QtCore.QEventLoop.ProcessEventsFlag.AllEvents, 5)
    window.makeCurrent()
    renderer = GL.glGetString(GL.GL_RENDERER).decode()
    window.doneCurrent()
    times = [when for when, _ in window.shown]
    rates = [1.0 / (b - a) for a, b in zip(times, times[1:])]
    shown = window.shown
    window.close()
    due = shown[-1][1] - shown[0][1] + 1
    return {"play_fps_median": round(statistics.median(rates), 2),
            "play_fps_p5": round(float(numpy.percentile(rates, 5)), 2),
            "play_dropped": window.dropped, "play_due": due,
            "window_first_frame_s": round(times[0] - opened, 2)}, renderer@}

@d Write the player's table and numbers
@{def _write(numbers, machine):
    OUTPUT.parent.mkdir(parents=True, exist_ok=True)
    special = {c: "\\" + c for c in "&%$#_{}"}
    lines = [f"\\newcommand{{\\playerMachine}}"
             f"{{{''.join(special.get(c, c) for c in machine)}}}",
             f"\\newcommand{{\\playerPlaySize}}"
             f"{{{PLAY_SIZE[0]}$\\times${PLAY_SIZE[1]}}}",
             f"\\newcommand{{\\playerPlaySeconds}}{{{PLAY_SECONDS:g}}}",
             f"\\newcommand{{\\playerFilmFps}}{{{_film_fps():g}}}",
             f"\\newcommand{{\\playerExportFrames}}{{{EXPORT_FRAMES}}}",
             f"\\newcommand{{\\playerExportSize}}"
             f"{{{EXPORT_SIZE[0]}$\\times${EXPORT_SIZE[1]}}}",
             "\\newcommand{\\playerAt}[1]{\\csname player:#1\\endcsname}"]
    lines += [f"\\expandafter\\def\\csname player:{name}\\endcsname{{{value}}}"
              for name, value in numbers.items()]
    write_file(OUTPUT.with_name("player_numbers.tex"), "\n".join(lines) + "\n")
    write_csv(OUTPUT, [("measure", "value"), ("machine", machine), *numbers.items()])
    print(f"wrote {OUTPUT}")


def _film_fps():
    return float(load_project(DEMO).timeline.fps)@}

\section{How the player is tested}
\label{sec:player-tests}

The tests run the command as a user runs it, in a process of its own with no
display, on a small film made for them: the scenes of the demo project as
three clips with a gap of 0.25\,s between the first two, 2.25\,s in all,
at 8 frames per second and $64\times36$ pixels. Its times are multiples of
$1/8$, which binary floats hold exactly, so that no clip boundary of the
test depends on rounding. The frame arithmetic and the
parsing of the settings are tested as the plain functions they are.

@o tests/test_player_timing.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""The player's frame arithmetic: exact frame times, counts, and ranges that join."""

from fractions import Fraction

import pytest

from qde.player.timing import (PlayerError, frame_count, frame_span, frame_time,
                               parse_fps, parse_range, parse_size)

NTSC = Fraction(30000, 1001)


@<Test reading rates and timing frames@>


@<Test counting frames and joining ranges@>@}

@d Test reading rates and timing frames
@{def test_a_rate_is_read_exactly():
    assert parse_fps("30000/1001") == NTSC
    assert parse_fps("29.97") == Fraction(2997, 100)
    assert parse_fps(" 24 ") == 24
    for wrong in ("0", "-5", "abc", "1/0", "5000"):
        with pytest.raises(PlayerError, match="--fps"):
            parse_fps(wrong)


def test_frame_times_come_from_the_frame_number_and_are_not_added_up():
    assert frame_time(1_000_000, NTSC) == float(Fraction(1_000_000 * 1001, 30000))
    added = 0.0
    for _ in range(100_000):
        added += float(1 / NTSC)
    assert added != frame_time(100_000, NTSC)
    assert frame_time(3, Fraction(10), start=2) == 2.3@}

@d Test counting frames and joining ranges
@{def test_the_frame_count_is_the_rounded_product_of_duration_and_rate():
    assert frame_count(20.0, NTSC) == 599
    assert frame_count(1.8, Fraction(10)) == 18
    assert frame_count(0.0, NTSC) == 0


def test_ranges_in_seconds_and_frames_that_share_a_bound_join_into_the_whole():
    count = frame_count(20.0, NTSC)
    parts = [frame_span(parse_range(text), NTSC, count)
             for text in (":2.5", "2.5:90f", "90f:10", "10:")]
    assert [i for part in parts for i in part] == list(range(count))
    assert frame_span(parse_range("60f:120f"), NTSC, count) == range(60, 120)
    assert frame_span(parse_range("19.9:99"), NTSC, count) == range(597, 599)


def test_bad_ranges_and_sizes_are_refused_with_the_option_named():
    for wrong in ("5", "a:b", "1:2:3", "-1:2", "5f5:"):
        with pytest.raises(PlayerError, match="--range"):
            parse_range(wrong)
    with pytest.raises(PlayerError, match="no frame"):
        frame_span(parse_range("5:2"), NTSC, 599)
    assert parse_size("64x36") == (64, 36)
    for wrong in ("64", "0x10", "64x", "ax3", "10000x10"):
        with pytest.raises(PlayerError, match="--size"):
            parse_size(wrong)@}

The export's tests share the film and one export of all its frames, made
with two processes, so that the pool is what most tests check.

@o tests/test_player_export.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""Headless export: frames as qde.render draws them, videos of every frame, ranges
that join, interruptions that lose nothing, and one line for every error."""

@<Import for the export tests and define their helpers@>


@<Test that the export writes every frame of the film@>


@<Test that a frame is the picture qde.render makes of its scene@>


@<Test that parts rendered apart join into the whole@>


@<Test that the video holds every frame@>


@<Test that an interrupted export loses nothing@>


@<Test that every error is one line and leaves no file@>


@<Test that a bad project is named and that the export needs no Qt@>@}

@d Import for the export tests and define their helpers
@{import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import imageio_ffmpeg
import numpy as np
import pytest
from PIL import Image

from qde.player.__main__ import main as play

BUILD = Path(__file__).resolve().parent.parent / "build"
if not (BUILD / "qde").is_dir():
    BUILD = Path(__file__).resolve().parent.parent
DEMO = BUILD / "qde" / "projects" / "demo.json"
CLIPS = ((0.0, 0.75), (1.0, 0.5), (1.5, 0.75))   # (start, duration); 8 fps
RENDER_ALL = ("import json, sys; from qde.render.__main__ import main; "
              "sys.exit(max(main(command) for command in json.loads(sys.argv[1])))")


@<Run the player as a command for the export tests@>


@<Make the export tests' film and export it whole@>@}

The command runs with no display, and with the tangled package first on
Python's path.

@d Run the player as a command for the export tests
@{def environment():
    plain = {key: value for key, value in os.environ.items()
             if key not in ("DISPLAY", "WAYLAND_DISPLAY")}
    path = os.pathsep.join(filter(None, (str(BUILD), os.environ.get("PYTHONPATH"))))
    return dict(plain, PYTHONPATH=path)


def player(*arguments, **options):
    command = [sys.executable, "-m", "qde.player", *map(str, arguments)]
    return subprocess.Popen(command, env=environment(), stderr=subprocess.PIPE,
                            text=True, **options)


def run_player(*arguments):
    process = player(*arguments)
    _, errors = process.communicate(timeout=180)
    return process.returncode, errors


def frames_of(folder):
    return {path.name: np.asarray(Image.open(path))
            for path in sorted(folder.iterdir())}@}

@d Make the export tests' film and export it whole
@{@@pytest.fixture(scope="module")
def film(tmp_path_factory):
    """The demo's scenes as three clips, a gap after the first; its file's path."""
    document = json.loads(DEMO.read_text())
    names = [scene["name"] for scene in document["scenes"]]
    document["version"] = 2
    document["timeline"] = {"fps": 8, "tempo": None, "loop": None, "clips": [
        {"scene": name, "start": start, "duration": duration, "offset": 0.0}
        for name, (start, duration) in zip(names, CLIPS)]}
    path = tmp_path_factory.mktemp("film") / "film.json"
    path.write_text(json.dumps(document))
    return path


@@pytest.fixture(scope="module")
def whole(film, tmp_path_factory):
    """Every frame of the film at 64x36, exported with two jobs."""
    folder = tmp_path_factory.mktemp("whole")
    status, errors = run_player(film, "--frames", folder, "--size", "64x36",
                                "--jobs", 2)
    assert status == 0, errors
    return folder, errors@}

@d Test that the export writes every frame of the film
@{def test_the_export_writes_every_frame_of_the_film_and_says_how_far_it_is(whole):
    folder, errors = whole
    frames = frames_of(folder)
    assert list(frames) == [f"frame_{i:06d}.png" for i in range(18)]
    assert all(pixels.shape == (36, 64, 3) for pixels in frames.values())
    last = errors.splitlines()[-1]
    assert last.startswith("qde.player: [####################] 18/18 frames")
    assert "fps" in errors and "left" in errors
    assert not frames["frame_000006.png"].any() and frames["frame_000008.png"].any()@}

The pictures of \texttt{qde.render} are made by its \texttt{main}, the
function the command runs, called in one process for all of them, which
spares the start of an interpreter for each. (No test here draws with GL in
the process of the tests: Qt windows of earlier tests may still answer
their timers there, and would find the headless context current.) Frame
$i$ shows, at $t_i = i/8$, the clip at $t_i$ at its local time; so
\texttt{qde.render} of that clip's scene at that local time must give the
same picture to the bit. The frames checked are the first of every clip and
the last of the first.

@d Test that a frame is the picture qde.render makes of its scene
@{def test_a_frame_is_the_picture_qde_render_makes_of_its_scene(film, whole, tmp_path):
    names = [scene["name"] for scene in json.loads(film.read_text())["scenes"]]
    commands = []
    for index in (0, 5, 8, 12, 17):
        t = index / 8
        (start, _), name = next(((s, d), n) for (s, d), n in zip(CLIPS, names)
                                if s <= t < s + d)
        commands.append([str(film), "--scene", name, "--time", repr(t - start),
                         "--size", "64x36", "-o", str(tmp_path / f"{index}.png")])
    done = subprocess.run([sys.executable, "-c", RENDER_ALL, json.dumps(commands)],
                          env=environment(), capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    for index in (0, 5, 8, 12, 17):
        frame = np.asarray(Image.open(whole[0] / f"frame_{index:06d}.png"))
        picture = np.asarray(Image.open(tmp_path / f"{index}.png"))
        assert np.array_equal(frame, picture), index@}

Two parts, \texttt{:0.7} (frames 0 to 5) and \texttt{6f:} (frames 6 to
17), are rendered into one folder; the folder
must end up holding the whole film's frames, and only those.

@d Test that parts rendered apart join into the whole
@{def test_parts_rendered_apart_join_into_the_whole(film, whole, tmp_path):
    for part in (":0.7", "6f:"):
        status, errors = run_player(film, "--frames", tmp_path, "--size", "64x36",
                                    "--range", part)
        assert status == 0, errors
    joined, expected = frames_of(tmp_path), frames_of(whole[0])
    assert list(joined) == list(expected)
    assert all(np.array_equal(joined[name], expected[name]) for name in expected)@}

The video is made at the NTSC rate, $\operatorname{round}(2.25 \cdot
30000/1001) = 67$ frames, and decoded back with the same ffmpeg; H.264 is
lossy, so its first frame is compared with the PNG of the same time only
roughly.

@d Test that the video holds every frame
@{def test_the_video_decodes_to_every_frame_of_the_film(film, whole, tmp_path):
    video = tmp_path / "film.mp4"
    status, errors = run_player(film, "--video", video, "--size", "64x36",
                                "--fps", "30000/1001")
    assert status == 0, errors
    assert sorted(path.name for path in tmp_path.iterdir()) == ["film.mp4"]
    decoded = subprocess.run(
        [imageio_ffmpeg.get_ffmpeg_exe(), "-v", "error", "-i", str(video), "-f",
         "rawvideo", "-pix_fmt", "rgb24", "pipe:1"], capture_output=True, timeout=120)
    assert decoded.returncode == 0, decoded.stderr
    assert len(decoded.stdout) == 67 * 64 * 36 * 3
    first = np.frombuffer(decoded.stdout[:64 * 36 * 3], np.uint8).reshape(36, 64, 3)
    png = np.asarray(Image.open(whole[0] / "frame_000000.png"))
    assert np.abs(first.astype(int) - png).mean() < 6@}

An export at 40 frames per second (90 frames) is stopped by SIGINT while
it runs with two processes, and another by SIGKILL with one; both are run
again to the end. The frames that were there must not be rendered again,
no temporary file may be left once the run is complete,
(their files keep their modification times), and the finished folder must
hold the film: frame $5j$ at 40 frames per second is at $t = j/8$, the
time of the whole export's frame $j$, and the two must be the same picture,
which checks the frame arithmetic of two rates on the way.

@d Test that an interrupted export loses nothing
@{def interrupted(film, folder, stop, jobs):
    process = player(film, "--frames", folder, "--size", "64x36", "--fps", 40,
                     "--jobs", jobs)
    deadline = time.monotonic() + 120
    while len(list(folder.glob("*.png"))) < 3 and time.monotonic() < deadline:
        time.sleep(0.01)
    process.send_signal(stop)
    _, errors = process.communicate(timeout=60)
    return process.returncode, errors


@@pytest.mark.parametrize("stop, jobs", [(signal.SIGINT, 2), (signal.SIGKILL, 1)])
def test_an_interrupted_export_keeps_its_frames_and_a_rerun_finishes_it(
        film, whole, tmp_path, stop, jobs):
    status, errors = interrupted(film, tmp_path, stop, jobs)
    kept = {path.name: path.stat().st_mtime_ns for path in tmp_path.glob("*.png")}
    assert 3 <= len(kept) < 90
    if stop == signal.SIGINT:
        assert status == 130
        assert errors.splitlines()[-1].startswith("qde.player: interrupted; ")
        assert not list(tmp_path.glob(".*.tmp"))
    status, errors = run_player(film, "--frames", tmp_path, "--size", "64x36",
                                "--fps", 40)
    assert status == 0, errors
    assert not list(tmp_path.glob(".*.tmp"))
    frames, expected = frames_of(tmp_path), frames_of(whole[0])
    assert len(frames) == 90
    assert all(kept[name] == (tmp_path / name).stat().st_mtime_ns for name in kept)
    for index in range(18):
        assert np.array_equal(frames[f"frame_{5 * index:06d}.png"],
                              expected[f"frame_{index:06d}.png"]), index@}

Errors of the settings are checked in this process, through \texttt{main},
which is what the command runs (none of them gets as far as drawing); every one must be a single line that names the problem,
with a non-zero status and no file left in the output folder.

@d Test that every error is one line and leaves no file
@{@@pytest.mark.parametrize("arguments, says", [
    (["--fps", "0"], "--fps"), (["--size", "64"], "--size"),
    (["--range", "2:1"], "no frame"), (["--range", "x"], "--range"),
    (["--jobs", "0"], "--jobs"), (["--loop"], "--loop is for the window"),
    (["--video", "{out}/v.mp4", "--size", "63x36"], "even width"),
    (["--video", "{out}/v.mp4", "--ffmpeg", "/no/ffmpeg"], "no such program"),
    (["--frames", "{out}/file/frames"], "cannot write here"),
    (["--video", "{out}/no/v.mp4"], "cannot write here")])
def test_every_error_is_one_line_and_leaves_no_file(film, tmp_path, capsys,
                                                    arguments, says):
    (tmp_path / "file").write_text("not a folder")
    arguments = [a.replace("{out}", str(tmp_path)) for a in arguments]
    if not any(a in arguments for a in ("--frames", "--video")):
        arguments += ["--frames", str(tmp_path / "frames")]
    status = play([str(film), "--size", "16x8", *arguments])
    errors = capsys.readouterr().err.splitlines()
    assert status != 0
    assert len(errors) == 1 and errors[0].startswith("qde.player: ")
    assert says in errors[0]
    assert sorted(path.name for path in tmp_path.rglob("*")) == ["file"]@}

An ffmpeg that fails (here \texttt{false}, which fails at once) is one line
too, and leaves no video. A project that cannot be read is named in the
line; and the export, run as the command runs it, never loads Qt.

@d Test that a bad project is named and that the export needs no Qt
@{def test_an_ffmpeg_that_fails_is_one_line_and_leaves_no_video(film, tmp_path):
    status, errors = run_player(film, "--video", tmp_path / "v.mp4", "--size",
                                "16x8", "--ffmpeg", "false")
    assert status == 1 and errors.splitlines()[-1].startswith("qde.player: ffmpeg ")
    assert not list(tmp_path.iterdir())


def test_a_project_that_cannot_be_read_is_named(tmp_path, capsys):
    assert play([str(tmp_path / "none.json"), "--frames", str(tmp_path / "f")]) == 1
    assert "none.json" in capsys.readouterr().err


def test_the_export_imports_no_qt(film, tmp_path):
    script = ("import sys; from qde.player.__main__ import main; "
              f"status = main([{str(film)!r}, '--frames', {str(tmp_path)!r}, "
              "'--size', '16x8', '--range', '0f:1f']); "
              "print(status, sorted(m for m in sys.modules if 'Qt' in m))")
    done = subprocess.run([sys.executable, "-c", script], env=environment(),
                          capture_output=True, text=True, timeout=120)
    assert done.stdout.split() == ["0", "[]"], done.stderr@}

The window is tested in this process under the harness's virtual X server,
with real key events from Qt's test library. The first test runs the
command's \texttt{main} and drives the window it opens: it plays, Space
pauses it, Home, → and ← seek, and Esc ends \texttt{main} with status 0.

@o tests/test_player_window.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""The player's window under Xvfb: it plays, pauses, seeks and quits on Esc with
exit status 0, and a scene change stalls no frame."""

@<Import for the window tests and define their helpers@>


@<Test that the window plays, seeks and quits on Esc@>


@<Test that a scene change stalls no frame@>


@<Test that the window loops and shows its rate@>@}

@d Import for the window tests and define their helpers
@{import json
import statistics
from pathlib import Path

import pytest

from qde.editor.qt import Qt, QtCore, QtTest, QtWidgets, use_gl33_core
from qde.model import load_project
from qde.player.__main__ import main
from qde.player.timing import parse_fps
from qde.player.window import PlayerWindow

BUILD = Path(__file__).resolve().parent.parent / "build"
if not (BUILD / "qde").is_dir():
    BUILD = Path(__file__).resolve().parent.parent
DEMO = BUILD / "qde" / "projects" / "demo.json"


@@pytest.fixture
def film(tmp_path):
    """The demo's scenes as three clips of 0.5 s each, 1.5 s in all."""
    document = json.loads(DEMO.read_text())
    names = [scene["name"] for scene in document["scenes"]]
    document["version"] = 2
    document["timeline"] = {"fps": 10, "tempo": None, "loop": None, "clips": [
        {"scene": name, "start": 0.5 * i, "duration": 0.5, "offset": 0.0}
        for i, name in enumerate(names[:3])]}
    path = tmp_path / "film.json"
    path.write_text(json.dumps(document))
    return path


def press(window, key):
    QtTest.QTest.keyClick(window, key)
    QtWidgets.QApplication.processEvents()@}

@d Test that the window plays, seeks and quits on Esc
@{def test_the_window_plays_pauses_seeks_and_quits_on_escape(qtbot, film):
    failures = []

    def drive():
        window = next(widget for widget in QtWidgets.QApplication.topLevelWidgets()
                      if isinstance(widget, PlayerWindow) and widget.isVisible())
        try:
            qtbot.waitUntil(lambda: bool(window.shown) and window.shown[-1][1] >= 2,
                            timeout=30000)
            press(window, Qt.Key.Key_Space)
            paused_at = window.index
            qtbot.wait(300)
            assert window.paused and window.index == paused_at
            for key, frame in ((Qt.Key.Key_Home, 0), (Qt.Key.Key_Right, 10),
                               (Qt.Key.Key_Right, 14), (Qt.Key.Key_Left, 4)):
                press(window, key)
                qtbot.waitUntil(lambda: window.shown[-1][1] == frame, timeout=10000)
        except BaseException as error:
            failures.append(error)
        finally:
            press(window, Qt.Key.Key_Escape)

    QtCore.QTimer.singleShot(0, drive)
    assert main([str(film), "--size", "160x90", "--fps", "10"]) == 0
    if failures:
        raise failures[0]@}

The second test plays the whole film at $160\times90$ and 30 frames per
second, small enough that even a loaded machine with two cores draws every
frame in time, so that the intervals between frames are the frame period
but for a stall. Two scene changes happen while it plays; the interval that
ends with the first frame of the new scene, and the one after it, may be no
longer than twice the median interval, and no program may have been built
after the clock started. (A stall elsewhere, from a machine busy with other
work, is not what the test is about, and does not fail it.) With the warm-up of Section~\ref{sec:film-renderer} taken
out and Mesa's disk cache of shaders switched off
(\texttt{MESA\_SHADER\_CACHE\_DISABLE=true}), llvmpipe translates each
new scene's shader at its first frame, the window drops more than half of
the film's frames, and this test fails; with the cache on, a shader that an
earlier run translated comes from the disk, and a broken warm-up may go
unnoticed on a machine that has run the tests before.

@d Test that a scene change stalls no frame
@{def test_a_scene_change_during_playback_stalls_no_frame(qtbot, film):
    use_gl33_core()
    project = load_project(film)
    window = PlayerWindow(project, parse_fps("30"))
    qtbot.addWidget(window)
    window.resize(160, 90)
    window.show()
    qtbot.waitUntil(lambda: window.paused, timeout=60000)
    shown, firsts = window.shown, [round(clip.start * 30)
                                   for clip in project.timeline.clips[1:]]
    intervals = [b - a for (a, _), (b, _) in zip(shown, shown[1:])]
    changes = [k for k, ((_, i), (_, j)) in enumerate(zip(shown, shown[1:]))
               if any(i < first <= j for first in firsts)]
    around = [intervals[k] for change in changes for k in (change, change + 1)
              if k < len(intervals)]
    assert len(shown) >= 35 and len(changes) == 2
    assert max(around) <= 2 * statistics.median(intervals), (around, intervals)
    assert window.films.compile_count == window.compiles_before_playing
    window.close()@}

With \texttt{--loop} the film starts again after its last frame, and
\texttt{--stats} writes the rate over the picture; without a display the
command says that it has none and points to the export.

@d Test that the window loops and shows its rate
@{def test_the_window_loops_and_shows_its_rate(qtbot, film):
    use_gl33_core()
    window = PlayerWindow(load_project(film), parse_fps("30"), loop=True, stats=True)
    qtbot.addWidget(window)
    window.resize(160, 90)
    window.show()
    numbers = lambda: [index for _, index in window.shown]  # noqa: E731
    qtbot.waitUntil(lambda: any(b < a for a, b in zip(numbers(), numbers()[1:])),
                    timeout=60000)
    assert not window.paused and "fps" in window._stats.text()
    window.close()


def test_without_a_display_the_player_says_so(film, monkeypatch, capsys):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main([str(film)]) == 1
    assert "no display" in capsys.readouterr().err@}

A last test reads the tangled \texttt{pyproject.toml} and checks that every
command it declares names a function that exists; installing the package
into a fresh virtual environment (\texttt{python -m venv /tmp/v \&\&
/tmp/v/bin/pip install --no-deps --no-build-isolation build/}) gives the
three commands, which was tried by hand, but takes too long for every run
of the tests.

@o tests/test_packaging.py
@{# Tangled from chapters/player.w: edit the chapter, not this file.
"""pyproject.toml in build/: its commands name functions that exist."""

import importlib
import tomllib
from pathlib import Path

BUILD = Path(__file__).resolve().parent.parent / "build"
if not (BUILD / "pyproject.toml").exists():
    BUILD = Path(__file__).resolve().parent.parent


def test_every_command_of_the_package_names_a_function_that_exists():
    project = tomllib.loads((BUILD / "pyproject.toml").read_text())["project"]
    scripts = project["scripts"]
    assert set(scripts) == {"qde", "qde-player", "qde-render"}
    for command, target in scripts.items():
        module, _, function = target.partition(":")
        assert callable(getattr(importlib.import_module(module), function)), command
    assert "imageio-ffmpeg" in project["dependencies"]@}
