\chapter{The editor}
\label{chap:editor}

The editor is the face of QDE that a user sees first.  This chapter is
being written; it begins with the one module through which the user
interface reaches Qt.

\section{Qt behind one door}
\label{sec:qt-door}

Every module of the user interface imports Qt from \texttt{qde.editor.qt}
and from nowhere else, so that a move from PyQt5 to PyQt6 touches this one
file.  Two things make that promise hold.  The modules use Qt's enumerations
by their full, scoped names (\texttt{Qt.Key.Key\_Tab} rather than
\texttt{Qt.Key\_Tab}), which PyQt5 accepts and PyQt6 requires; and the few
classes that Qt~6 moved to another module (\texttt{QAction},
\texttt{QShortcut}, \texttt{QOpenGLWidget}) are taken from here by name.
A test of the architecture chapter checks that no other module imports
\texttt{PyQt5}.

@o qde/editor/qt.py
@{"""The one door through which QDE's user interface imports Qt (PyQt5 today)."""

from PyQt5 import QtCore, QtGui, QtWidgets
from PyQt5.QtCore import Qt
from PyQt5.QtCore import pyqtSignal as Signal
from PyQt5.QtWidgets import QAction, QActionGroup, QOpenGLWidget, QShortcut

QT_BINDING = "PyQt5"


@<Ask Qt for OpenGL 3.3 core contexts@>


__all__ = ["QAction", "QActionGroup", "QOpenGLWidget", "QShortcut", "QT_BINDING", "Qt",
           "QtCore", "QtGui", "QtWidgets", "Signal", "use_gl33_core"]@}

The renderer's shaders are GLSL 3.30, so every GL context the editor opens
must be an OpenGL 3.3 core-profile one.  Qt takes the format of a widget's
context from the application's default format, which must be set before
the first widget is made.

@d Ask Qt for OpenGL 3.3 core contexts
@{def use_gl33_core():
    """Make OpenGL 3.3 core the format of every GL context Qt opens from now on."""
    form = QtGui.QSurfaceFormat()
    form.setVersion(3, 3)
    form.setProfile(QtGui.QSurfaceFormat.OpenGLContextProfile.CoreProfile)
    QtGui.QSurfaceFormat.setDefaultFormat(form)@| use_gl33_core QT_BINDING @}
