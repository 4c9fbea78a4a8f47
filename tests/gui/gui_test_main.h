#pragma once
// main() of the QtTest GUI tests: the VTK surface format, a QApplication under a test
// organisation (its own QSettings), then the test object.

#include <QApplication>
#include <QString>
#include <QTest>

#include "widgets/scene_view.h"

namespace aerotri::test {

template <typename Test>
int RunGuiTest(int argc, char** argv, const char* application_name) {
  widgets::SetDefaultSurfaceFormatForVtk();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("AerotriTest"));
  QApplication::setApplicationName(QString::fromLatin1(application_name));
  Test test;
  return QTest::qExec(&test, argc, argv);
}

}  // namespace aerotri::test
