" Vim syntax file
" Language:    AL, the action language of alc (grammar/al.lark)
" Filenames:   *.al (with editors/vim/ftdetect/al.vim)
"
" The same tokens as editors/vscode/syntaxes/al.tmLanguage.json, without its
" sections: tests/test_editors.py checks that every keyword of grammar/al.lark
" is listed here.

if exists("b:current_syntax")
  finish
endif

let s:cpo_save = &cpo
set cpo&vim

syn case match
syn iskeyword @,48-57,_

" Keywords win over the matches below wherever they stand.
syn keyword alSection    sorts objects statics fluents actions laws defaults initially history goal
syn keyword alKeyword    causes if impossible unless prefer over not plain except
syn keyword alModifier   basic defined agent exogenous
syn keyword alBuiltin    obs hpd
syn keyword alBoolean    true false

syn match   alName       "\<[a-z][A-Za-z0-9_]*\>"
syn match   alPredicate  "\<[a-z][A-Za-z0-9_]*\>\ze\s*("
" A functional fluent's name stands before a colon too: `basic on : box.`
syn match   alLabel      "\%(\<\%(basic\|defined\)\s\+\)\@<!\<[a-z][A-Za-z0-9_]*\>\ze\s*:[:+-]\@!"
syn match   alVariable   "\<[A-Z][A-Za-z0-9_]*\>\|\<_\>"
syn match   alNumber     "\<[0-9]\+\>"
syn match   alOperator   "::\|\.\.\|:+\|!=\|<=\|>=\|[=<>+*/\\|-]"
syn match   alNeck       ":-\|<-"
syn match   alPeriod     "\.\@1<!\.\.\@!"

" A line comment is defined first: where both start (at `%*`), the block wins.
syn keyword alTodo       TODO FIXME XXX contained
syn match   alLineComment "%.*$" contains=alTodo,@Spell
syn region  alBlockComment start="%\*" end="\*%" contains=alTodo,@Spell

syn sync minlines=200

hi def link alSection      PreProc
hi def link alKeyword      Keyword
hi def link alModifier     StorageClass
hi def link alBuiltin      Special
hi def link alBoolean      Boolean
hi def link alName         Constant
hi def link alPredicate    Function
hi def link alLabel        Label
hi def link alVariable     Identifier
hi def link alNumber       Number
hi def link alOperator     Operator
hi def link alNeck         Error
hi def link alPeriod       Delimiter
hi def link alTodo         Todo
hi def link alLineComment  Comment
hi def link alBlockComment Comment

let b:current_syntax = "al"

let &cpo = s:cpo_save
unlet s:cpo_save
