# A tab used for indentation.
name: r
links: [base, upper]
joints:
	- {name: shoulder, type: continuous, parent: base, child: upper}
