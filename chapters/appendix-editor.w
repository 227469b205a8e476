\section{The editor package}

@o qde/editor/__init__.py
@{"""QDE's editor: the user-interface layer (Qt, through qde.editor.qt only)."""@}
