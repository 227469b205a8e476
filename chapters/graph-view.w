% Placeholder: this chapter is being written (issue 9).
