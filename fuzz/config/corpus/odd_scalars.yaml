x: &a [*a]
k: !!binary aGVsbG8=
n: .nan
i: .inf
big: 1e999
neg: -0x10
"q": ~
