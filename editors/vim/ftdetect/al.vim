" .al files are AL, the action language of alc. Vim and Neovim 0.7 take them
" for Perl (`setf perl`); `set filetype` runs after that and overrides it.
autocmd BufNewFile,BufRead *.al set filetype=al
