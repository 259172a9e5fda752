"""The URDF's XML tree: one safe parser and the element helpers reading and validating share.

Parsing never resolves entities or touches the network (a URDF is untrusted input); comments and
processing instructions are skipped by the helpers. Tags match as urdfdom (TinyXML) matches them,
by their written name: ``<joint>`` in a default namespace is a joint, ``<drake:joint>`` is not,
and a prefix used without being declared (a Spot URDF's ``drake:`` tags) is read, as urdfdom
reads it, instead of refusing the file (:func:`undeclared_prefixes` names them for a warning).
"""

from __future__ import annotations

from collections.abc import Iterator

from lxml import etree


def parse_urdf(xml: str, path: str = "") -> etree._Element:
    """Parse URDF text once; callers share the tree and must not modify it."""
    # The declaration may name another encoding; the text is already decoded, so force UTF-8.
    parser = etree.XMLParser(encoding="utf-8", resolve_entities=False, no_network=True,
                             huge_tree=True)
    data = xml.encode("utf-8")
    try:
        return etree.fromstring(data, parser, base_url=path or None)
    except etree.XMLSyntaxError as error:
        if error.code != _UNDEFINED_PREFIX:
            raise
        recovering = etree.XMLParser(encoding="utf-8", resolve_entities=False, no_network=True,
                                     huge_tree=True, recover=True)
        root = etree.fromstring(data, recovering, base_url=path or None)
        if root is None or any(e.type != _UNDEFINED_PREFIX for e in recovering.error_log):
            raise error from None  # something else is wrong too: the strict parser's message
        return root


_UNDEFINED_PREFIX = 201  # libxml2's XML_NS_ERR_UNDEFINED_NAMESPACE


def undeclared_prefixes(root) -> list[str]:
    """The namespace prefixes used in tags or attributes without a declaration."""
    found: set[str] = set()
    for el in root.iter(etree.Element):
        names = [el.tag, *el.attrib] if isinstance(el.tag, str) else []
        found.update(n.split(":", 1)[0] for n in names if ":" in n and not n.startswith("{"))
    return sorted(found)


def local_name(el) -> str:
    """Return the tag of ``el`` as urdfdom reads it (``prefix:name`` when prefixed).

    A default namespace is dropped; comments and processing instructions give "".
    """
    if not isinstance(el.tag, str):
        return ""
    if not el.tag.startswith("{"):
        return el.tag  # no namespace, or an undeclared prefix kept in the tag
    name = etree.QName(el).localname
    return f"{el.prefix}:{name}" if el.prefix else name


def xml_children(el, tag: str) -> Iterator[etree._Element]:
    """The child elements of ``el`` whose local tag is ``tag``, in document order."""
    return (c for c in el if isinstance(c.tag, str) and local_name(c) == tag)


def xml_child(el, tag: str):
    """The first child element of ``el`` with local tag ``tag``, or None."""
    return next(xml_children(el, tag), None)
